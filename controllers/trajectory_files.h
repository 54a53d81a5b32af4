// Writing recorded rollouts: an OpenSim motion (.mot) and a CSV of everything recorded.
#pragma once

#include <string>
#include <vector>

#include "controllers/rollout.h"

namespace exoguard::controllers {

/// OpenSim Storage (.mot, version 1, inDegrees=yes): time, pelvis_tilt/list/rotation (body-fixed
/// Z-X-Y of the pelvis, as OpenSim's gait models), pelvis_tx/ty/tz (m), then the 23 coordinates
/// (deg) under the model's names. Written to a temporary file, then renamed.
void writeMotFile(const std::string& path, const model::HumanExoSystem& system,
                  const std::vector<RecordedStep>& steps, const std::string& name);

/// CSV with named columns: time_s, <coord>_rad, <coord>_torque_Nm, exo torques, pelvis and COM
/// position/velocity, foot forces and heel/toe positions, constraint violation.
void writeTrajectoryCsv(const std::string& path, const model::HumanExoSystem& system,
                        const std::vector<RecordedStep>& steps);

}  // namespace exoguard::controllers
