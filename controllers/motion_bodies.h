// A recorded rollout as body transforms, for the 3-D viewer (validation/viewer/README.md): every
// body's pose in G at a reduced frame rate, a shape to draw it with, the ground forces and the push.
#pragma once

#include <string>
#include <vector>

#include "controllers/rollout.h"
#include "model/push.h"

namespace exoguard::controllers {

/// What the motion file says about where it came from.
struct MotionBodiesInfo {
    std::string label;    ///< one line for the viewer's legend, e.g. "walking policy trained/walk"
    std::string command;  ///< the command line that made it
    std::string commit;   ///< source commit, or "unknown"
    double max_frame_rate_hz = 50.0;  ///< frames are every k-th recorded step, k the smallest at or under this rate
};

/// Writes `path` (JSON, format exoguard_motion_bodies version 1, validation/viewer/README.md):
/// metadata, the bodies of the human and the exo (name, group, parent, a box or capsule in the body
/// frame B), and per frame the time [s], every body's p_GB [m] and quaternion q_GB (w, x, y, z), the
/// ground force F_GFoot [N] on each foot with its application point p_GCop [m] (the centre of the
/// contact spheres' elastic normal forces; null without contact), and the push on the pelvis COM
/// (F_GPush [N], p_GPcom [m]; null when none acts).
///
/// The poses come from the recorded pelvis pose and the 23 coordinates: each frame's state is
/// realized anew (HumanExoSystem::setHumanState, which assembles the exo onto the person), not
/// stepped. Numbers are rounded to 0.1 mm, 1e-4 (quaternion components) and 0.1 N. Written to a
/// temporary file, then renamed.
/// @throws InputError if `steps` is empty or the file cannot be written.
void writeMotionBodiesJson(const std::string& path, const model::HumanExoSystem& system,
                           const std::vector<RecordedStep>& steps, const std::vector<model::Push>& pushes,
                           const MotionBodiesInfo& info);

/// The text writeMotionBodiesJson writes (for a file written later, e.g. by a report).
/// @throws InputError if `steps` is empty.
std::string makeMotionBodiesJson(const model::HumanExoSystem& system, const std::vector<RecordedStep>& steps,
                                 const std::vector<model::Push>& pushes, const MotionBodiesInfo& info);

/// Writes @p json (makeMotionBodiesJson's, or any text) to `path`, through a temporary file renamed
/// into place.
/// @throws InputError if it cannot be written.
void writeMotionBodiesText(const std::string& path, const std::string& json);

/// The same file as a script for a page opened from file:// (browsers refuse fetch() of local
/// files): `(window.EXOGUARD_MOTIONS = window.EXOGUARD_MOTIONS || []).push(<the JSON>);`.
/// @throws InputError if `jsonPath` cannot be read or `path` written.
void writeMotionBodiesScript(const std::string& path, const std::string& jsonPath);
/// The same from the JSON text itself (makeMotionBodiesJson's), named @p jsonName in its comment.
/// @throws InputError if `path` cannot be written.
void writeMotionBodiesScriptText(const std::string& path, const std::string& json, const std::string& jsonName);

}  // namespace exoguard::controllers
