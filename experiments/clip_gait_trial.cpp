#include "experiments/clip_gait_trial.h"

#include "experiments/rollout_gait_trial.h"
#include "model/inverse_dynamics.h"

namespace exoguard::validation {

GaitTrial makeClipGaitTrial(const model::HumanExoSystem& sys, const model::ReferenceMotion& clip, int cycles) {
    const double dt = 0.002;
    const int n = static_cast<int>(std::lround(cycles * clip.getPeriod() / dt));
    // Inverse dynamics on the smoothed clip (Fourier series, 8 harmonics ~ 6.3 Hz), over exactly
    // one cycle, repeated: the clip loops.
    const model::SmoothClip smooth(clip);
    const int perCycle = static_cast<int>(std::lround(clip.getPeriod() / dt));
    const double dtc = clip.getPeriod() / perCycle;
    std::vector<double> times;
    for (int i = 0; i < perCycle; ++i) times.push_back(i * dtc);
    const auto id = model::calcClipInverseDynamics(sys, smooth, times, 0.01);
    std::vector<model::ReferencePose> poses;
    // The angles themselves are the clip's (unfiltered); only the moments come from the smoothed
    // kinematics, as gait labs filter before inverse dynamics but report measured angles.
    for (int i = 0; i < n; ++i) poses.push_back(clip.sample(i * dtc));

    GaitTrial t = makeSizedGaitTrial(sys, n, "retargeted DeepMimic walking clip, inverse dynamics");
    for (auto& f : t.feet) f.contact.resize(n);
    t.F_GPelvisResidual.resize(3, n);
    t.M_GPelvisResidual.resize(3, n);
    t.F_GPush.setZero();
    const auto& coords = sys.getCoordinates();
    SimTK::State s = sys.makeDefaultState();
    auto put = [](Eigen::Matrix3Xd& m, int i, const SimTK::Vec3& v) { m.col(i) << v[0], v[1], v[2]; };
    for (int i = 0; i < n; ++i) {
        model::applyReferencePose(sys, poses[i], s);
        const auto& d = id[i % perCycle];
        t.time(i) = i * dtc;
        for (int k = 0; k < model::HumanExoSystem::kNumActuated; ++k) {
            t.q[coords[k].name](i) = poses[i].q[k];
            t.tau[coords[k].name](i) = d.tau[k];
        }
        for (int side = 0; side < 2; ++side) {
            const auto ht = sys.calcHeelAndToe(s, side);
            auto& f = t.feet[side];
            put(f.p_GHeel, i, ht[0]);
            put(f.p_GToe, i, ht[1]);
            put(f.F_GFoot, i, d.F_GFoot[side]);
            f.contact(i) = d.contact[side] ? 1.0 : 0.0;
        }
        put(t.p_GPelvis, i, poses[i].X_GP.p());
        put(t.v_GPelvis, i, poses[i].V_GP[1]);
        put(t.p_GCom, i, sys.calcHumanComPosition(s));
        put(t.v_GCom, i, sys.calcHumanComVelocity(s));
        put(t.F_GPelvisResidual, i, d.F_GPelvisResidual);
        put(t.M_GPelvisResidual, i, d.M_GPelvisResidual);
    }
    return t;
}

}  // namespace exoguard::validation
