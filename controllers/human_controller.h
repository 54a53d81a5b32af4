// What drives the human's 23 joint servos each control step.
#pragma once

#include <vector>

#include <Simbody.h>

#include "model/human_exo_system.h"

namespace exoguard::controllers {

/// A controller of the human's joints. Called once per control interval with the current state
/// (Stage::Velocity); controllers that model sensing latency keep their own delay lines.
class HumanController {
public:
    virtual ~HumanController() = default;
    /// Called when a rollout starts or branches (from `state`).
    virtual void reset(const model::HumanExoSystem& system, const SimTK::State& state) = 0;
    /// Writes the 23 servo commands for the next interval.
    virtual void compute(const model::HumanExoSystem& system, const SimTK::State& state,
                         std::vector<model::JointCommand>& commands) = 0;
};

}  // namespace exoguard::controllers
