#include "cli/motion_viewer.h"

#include <fmt/format.h>

#include "config/data_paths.h"
#include "config/input_error.h"

namespace exoguard::cli {

const std::vector<std::filesystem::path>& motionViewerFiles() {
    static const std::vector<std::filesystem::path> files = {
        "viewer.html", "viewer.js", "vendor/three/three.min.js", "vendor/three/LICENSE", "vendor/three/README.md"};
    return files;
}

namespace {
// Copies the viewer's files into dir; false (and a warning) if the data root lacks one.
bool copyViewerFiles(const std::filesystem::path& dir, std::ostream& err) {
    namespace fs = std::filesystem;
    // Every source file is checked before any is copied: no half viewer.
    const fs::path source = dataPath("validation/viewer");
    for (const fs::path& f : motionViewerFiles())
        if (!fs::is_regular_file(source / f)) {
            err << fmt::format("warning: {}: missing under the data root (EXOGUARD_DATA_DIR or the source tree); "
                               "the motion's body poses (motion_bodies.json) are written without the 3-D viewer\n",
                               (source / f).string());
            return false;
        }
    for (const fs::path& f : motionViewerFiles()) {
        fs::create_directories((dir / f).parent_path());
        std::error_code ec;
        fs::copy_file(source / f, dir / f, fs::copy_options::overwrite_existing, ec);
        if (ec) throw InputError(fmt::format("{}: cannot copy to {}: {}", (source / f).string(), (dir / f).string(),
                                             ec.message()));
    }
    return true;
}
}  // namespace

bool writeMotionViewer(const std::filesystem::path& dir, const model::HumanExoSystem& system,
                       const std::vector<controllers::RecordedStep>& steps, const std::vector<model::Push>& pushes,
                       const controllers::MotionBodiesInfo& info, std::ostream& err) {
    const std::string json = (dir / "motion_bodies.json").string();
    controllers::writeMotionBodiesJson(json, system, steps, pushes, info);
    controllers::writeMotionBodiesScript((dir / "motion_bodies.js").string(), json);
    return copyViewerFiles(dir, err);
}

bool writeMotionViewer(const std::filesystem::path& dir, const std::vector<validation::SectionMotion::File>& motions,
                       std::ostream& err) {
    for (const auto& m : motions) {
        controllers::writeMotionBodiesText((dir / (m.stem + ".json")).string(), m.json);
        controllers::writeMotionBodiesScriptText((dir / (m.stem + ".js")).string(), m.json, m.stem + ".json");
    }
    return copyViewerFiles(dir, err);
}

}  // namespace exoguard::cli
