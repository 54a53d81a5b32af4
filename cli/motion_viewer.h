// The 3-D motion viewer (validation/viewer/) beside a recorded motion: the page, its script and the
// vendored three.js, copied from the data root, with the motion as JSON and as a script the page
// loads from file://.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "controllers/motion_bodies.h"
#include "validation/report.h"

namespace exoguard::cli {

/// The viewer's files, relative to validation/viewer/ under the data root and to the folder they
/// are copied into.
const std::vector<std::filesystem::path>& motionViewerFiles();

/// Writes `dir`/motion_bodies.json (controllers/motion_bodies.h), `dir`/motion_bodies.js and copies
/// the viewer's files (viewer.html opens the motion). `dir` must exist. A data root without the
/// viewer's files (an EXOGUARD_DATA_DIR of only the model and reference data) gets the motion
/// files alone and a warning on `err` naming the missing file: the viewer is an extra of the
/// command's outputs, not a reason to fail it.
/// @return whether the viewer was copied.
/// @throws InputError if a file cannot be written.
bool writeMotionViewer(const std::filesystem::path& dir, const model::HumanExoSystem& system,
                       const std::vector<controllers::RecordedStep>& steps, const std::vector<model::Push>& pushes,
                       const controllers::MotionBodiesInfo& info, std::ostream& err);

/// A suite's motions (validation::SectionMotion): `dir`/STEM.json and STEM.js for each, and the
/// viewer's files, as above.
bool writeMotionViewer(const std::filesystem::path& dir, const std::vector<validation::SectionMotion::File>& motions,
                       std::ostream& err);

}  // namespace exoguard::cli
