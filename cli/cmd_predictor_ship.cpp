// exoguard predictor ship: trains the shipped fall predictors (issue 7) on the committed fall data and
// scores each with the command a user runs, so every number in trained/predictor-*/evaluate.json
// comes from exoguard itself. Run from the repository's root: the predictors go to
// trained/predictor-SENSORS, relative to the working directory.
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/artifact_dir.h"
#include "cli/commands.h"
#include "cli/fall_data_parts.h"
#include "cli/self_process.h"
#include "config/input_error.h"
#include "model/sensors.h"

namespace exoguard::cli {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

namespace {

struct ShipFlags {
    std::vector<std::string> sets = {"imu+encoder", "encoder", "imu"};
    std::string data_dir = "trained/fall-data-hipflex0125-7250";
    long long max_train = 0;
};

const fs::path kTrained = "trained";
// Two predictors at a time: one libsvm fit per core of the machine it was made for.
constexpr std::size_t kAtOnce = 2;

// Trains and evaluates one sensor set's predictor in trained/.predictor-SET.XXXXXX, then renames it
// to trained/predictor-SET.
void shipOne(const std::string& set, const fs::path& data, long long maxTrain, std::mutex& printing) {
    const fs::path dest = kTrained / ("predictor-" + set);
    TempDir tmp(kTrained, dest.filename().string(), "predictor ship");
    const fs::path& t = tmp.path();
    runSelfStep({"train", "predictor", "--sensors", set, "--data", data.string(), "--out", t.string(), "--max-train",
                 std::to_string(maxTrain)},
                t / "train.log");
    // The evaluation reads the directory it is given; it is renamed afterwards.
    runSelfStep({"evaluate", "predictor", t.string(), "--json"}, t / "evaluate.json.tmp");
    ordered_json ev = readJsonFile(t / "evaluate.json.tmp");
    ev["predictor"] = dest.string();
    writeJsonFile(t / "evaluate.json", ev);
    ordered_json meta = readJsonFile(t / "metadata.json");
    meta["shipped_by"] = fmt::format("exoguard predictor ship: trained and evaluated in a temporary directory under "
                                     "trained/ (the --out of \"command\"), then renamed to {}",
                                     dest.string());
    writeJsonFile(t / "metadata.json", meta);
    fs::remove(t / "evaluate.json.tmp");
    replaceDirectory(tmp, dest);
    const std::lock_guard<std::mutex> lock(printing);
    fmt::print("shipped {}\n", dest.string());
    std::fflush(stdout);
}

int ship(const ShipFlags& f) {
    std::set<std::string> seen;
    for (const std::string& s : f.sets) {
        model::parseSensorSet(s, "--sets");
        if (!seen.insert(s).second) throw InputError(fmt::format("--sets: '{}' given twice", s));
    }
    if (f.max_train < 0) throw InputError(fmt::format("--max-train = {}: expected >= 0 (0: all)", f.max_train));
    if (!fs::is_directory(kTrained))
        throw InputError("predictor ship: no folder trained/ here: run it from the repository's root");
    const fs::path data = fs::path(f.data_dir) / "falls_seed1.csv";  // not committed
    joinFallDataParts(f.data_dir, data);
    // Workers take the next set until none is left or one has failed; the first failure is rethrown.
    std::atomic<std::size_t> next{0};
    std::mutex printing, failing;
    std::exception_ptr failure;
    auto work = [&]() {
        for (std::size_t i; (i = next++) < f.sets.size();) {
            {
                const std::lock_guard<std::mutex> lock(failing);
                if (failure) return;
            }
            try {
                shipOne(f.sets[i], data, f.max_train, printing);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failing);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < std::min(kAtOnce, f.sets.size()); ++k) workers.emplace_back(work);
    for (std::thread& w : workers) w.join();
    if (failure) std::rethrow_exception(failure);
    return 0;
}

}  // namespace

Runner addPredictorCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("predictor", "Ship the fall predictors (train predictor, evaluate predictor)");
    cmd->require_subcommand(1);
    auto* sub = cmd->add_subcommand(
        "ship", "Join --data-dir's parts into DATA_DIR/falls_seed1.csv, then for each sensor set train a predictor and "
                "evaluate it in a temporary directory under trained/ and rename it to trained/predictor-SET (two at a "
                "time)");
    auto f = std::make_shared<ShipFlags>();
    sub->add_option("--sets", f->sets, "Sensor sets: imu, encoder, imu+encoder")->capture_default_str();
    sub->add_option("--data-dir", f->data_dir, "Folder of the fall dataset's parts (exoguard dataset pack)")
        ->capture_default_str();
    sub->add_option("--max-train", f->max_train, "Final fit on a random subset of this many (0: all)")
        ->capture_default_str();
    return [f]() { return exitCodeOfSteps("predictor ship", [&]() { return ship(*f); }); };
}

}  // namespace exoguard::cli
