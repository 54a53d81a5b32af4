// A fall predictor's model.svm (predictor/fall_predictor.h FallPredictor::load; simulate --device,
// evaluate predictor, train recovery --predictor): the fuzzer's bytes as model.svm in a folder whose
// scaling.txt and metadata.json are a real predictor's (tests/data/tiny_predictor).
// libsvm's own reader is not instrumented: what it would crash on must be refused before it reads.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "predictor/fall_predictor.h"
#include "tests/fuzz/fuzz_target.h"

namespace {
std::string predictorDir() {
    namespace fs = std::filesystem;
    static const std::string dir = [] {
        const fs::path d = fs::temp_directory_path() / ("exoguard_fuzz_" + std::to_string(::getpid()) + "_predictor");
        fs::create_directories(d);
        for (const char* f : {"scaling.txt", "metadata.json"})
            fs::copy_file(fs::path(EXOGUARD_FUZZ_PREDICTOR_DIR) / f, d / f, fs::copy_options::overwrite_existing);
        return d.string();
    }();
    return dir;
}
}  // namespace

void fuzzOne(const std::string& bytes) {
    const std::string dir = predictorDir();
    std::ofstream(dir + "/model.svm", std::ios::binary | std::ios::trunc) << bytes;
    (void)exoguard::learning::FallPredictor::load(dir);
}
