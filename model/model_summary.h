// The model as data: what `exoguard model --json` prints and the Python module's
// Model.describe() returns, built in one place so that both give the same numbers.
#pragma once

#include <nlohmann/json.hpp>

#include "model/human_exo_system.h"

namespace exoguard::model {

/// The person's profile: for young and older, per coordinate and direction the peak torque (the
/// bound's maximum over angle at zero speed), where it peaks, and the velocity curve; the time
/// constants and the reflex delay. For `paper`, a description of the ideal servos.
nlohmann::ordered_json describeHumanProfile(const HumanExoSystem& system);

/// Bodies, joints, limits, masses, constraint equations, every model parameter by path
/// (`parameters`, SI) and the person (`human_profile`).
nlohmann::json describeModel(const HumanExoSystem& system);

}  // namespace exoguard::model
