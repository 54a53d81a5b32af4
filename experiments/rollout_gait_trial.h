// A recorded rollout as a GaitTrial (simulated ground forces; servo plus passive joint torques as joint moments),
// and the gait statistics `simulate` reports.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/rollout.h"
#include "validation/gait_trial.h"

namespace exoguard::validation {

/// A GaitTrial of n samples for the model's human: time, feet (heel, toe, force), pelvis and COM
/// position and velocity, push force and the 23 coordinates' angles and moments sized (unset).
GaitTrial makeSizedGaitTrial(const model::HumanExoSystem& system, int n, const std::string& name);

GaitTrial makeRolloutGaitTrial(const model::HumanExoSystem& system, const controllers::RolloutResult& rollout,
                                           const std::vector<model::Push>& pushes, const std::string& name);

/// validation::calcGaitStatistics as JSON (speed, cadence, step lengths along the direction of
/// progression, symmetry, heading change); null fields where it gives NaN.
nlohmann::json calcGaitStatisticsJson(const GaitTrial& trial);

}  // namespace exoguard::validation
