// PD tracking of the reference motion: the servos follow the clip's joint angles and speeds.
#pragma once

#include "controllers/human_controller.h"
#include "controllers/pd_gains.h"
#include "model/reference_motion.h"

namespace exoguard::controllers {

/// Joint PD towards the reference at the current time (no balance: that is the policy's job).
class ClipTrackingController : public HumanController {
public:
    ClipTrackingController(const model::ReferenceMotion& reference, PdGains gains, double time_offset = 0);
    void reset(const model::HumanExoSystem&, const SimTK::State&) override {}
    void compute(const model::HumanExoSystem& system, const SimTK::State& state,
                 std::vector<model::JointCommand>& commands) override;

private:
    const model::ReferenceMotion& m_reference;
    PdGains m_gains;
    double m_offset;
};

}  // namespace exoguard::controllers
