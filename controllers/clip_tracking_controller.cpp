#include "controllers/clip_tracking_controller.h"

namespace exoguard::controllers {

ClipTrackingController::ClipTrackingController(const model::ReferenceMotion& reference, PdGains gains,
                                               double time_offset)
    : m_reference(reference), m_gains(gains), m_offset(time_offset) {}

void ClipTrackingController::compute(const model::HumanExoSystem&, const SimTK::State& state,
                                     std::vector<model::JointCommand>& commands) {
    const model::ReferencePose ref = m_reference.sample(state.getTime() + m_offset);
    commands.resize(kNumActuated);
    for (int i = 0; i < kNumActuated; ++i)
        commands[i] = {ref.q[i], ref.u[i], m_gains.kp[i], m_gains.kd[i], 0.0, m_gains.tau_max[i]};
}

}  // namespace exoguard::controllers
