#include "experiments/rollout_gait_trial.h"

#include <cmath>

#include "validation/gait_statistics.h"

namespace exoguard::validation {

GaitTrial makeSizedGaitTrial(const model::HumanExoSystem& sys, int n, const std::string& name) {
    GaitTrial t;
    t.name = name;
    t.body_mass = sys.getHumanMass();
    t.time.resize(n);
    for (auto& f : t.feet) {
        f.p_GHeel.resize(3, n);
        f.p_GToe.resize(3, n);
        f.F_GFoot.resize(3, n);
    }
    t.p_GPelvis.resize(3, n);
    t.v_GPelvis.resize(3, n);
    t.p_GCom.resize(3, n);
    t.v_GCom.resize(3, n);
    t.F_GPush.resize(3, n);
    for (const auto& c : sys.getCoordinates()) {
        t.q[c.name].resize(n);
        t.tau[c.name].resize(n);
    }
    return t;
}

GaitTrial makeRolloutGaitTrial(const model::HumanExoSystem& sys, const controllers::RolloutResult& r,
                                           const std::vector<model::Push>& pushes, const std::string& name) {
    const int n = static_cast<int>(r.steps.size());
    GaitTrial t = makeSizedGaitTrial(sys, n, name);
    const auto& coords = sys.getCoordinates();
    auto put = [](Eigen::Matrix3Xd& m, int i, const SimTK::Vec3& v) { m.col(i) << v[0], v[1], v[2]; };
    for (int i = 0; i < n; ++i) {
        const auto& s = r.steps[i];
        t.time(i) = s.t;
        for (int k = 0; k < model::HumanExoSystem::kNumActuated; ++k) {
            t.q[coords[k].name](i) = s.q[k];
            // The net joint moment, as inverse dynamics of the motion would find it and as Winter's
            // moments are: the servo's torque plus the joint's own damping, limit stop and spring
            // (the ankle's 50 N m/rad), which act across the joint like a person's passive tissue.
            t.tau[coords[k].name](i) = s.tau[k] + s.tau_passive[k];
        }
        for (int side = 0; side < 2; ++side) {
            put(t.feet[side].p_GHeel, i, s.p_heel[side]);
            put(t.feet[side].p_GToe, i, s.p_toe[side]);
            put(t.feet[side].F_GFoot, i, s.F_foot[side]);
        }
        put(t.p_GPelvis, i, s.p_GP);
        put(t.v_GPelvis, i, s.v_GP);
        put(t.p_GCom, i, s.p_GCom);
        put(t.v_GCom, i, s.v_GCom);
        const double dt = i + 1 < n ? r.steps[i + 1].t - s.t : 0.002;
        put(t.F_GPush, i, model::calcAveragePushForce(pushes, s.t, s.t + dt));
    }
    return t;
}

nlohmann::json calcGaitStatisticsJson(const GaitTrial& t) {
    const validation::GaitStatistics g = validation::calcGaitStatistics(t);
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j;
    j["speed_mps"] = num(g.speed_mps);
    j["steps"] = g.steps;
    j["cadence_steps_per_min"] = num(g.cadence_steps_per_min);
    j["step_length_left_m"] = num(g.step_length_left_m);
    j["step_length_right_m"] = num(g.step_length_right_m);
    j["step_time_left_s"] = num(g.step_time_left_s);
    j["step_time_right_s"] = num(g.step_time_right_s);
    j["step_length_symmetry"] = num(g.step_length_symmetry);
    j["step_time_symmetry"] = num(g.step_time_symmetry);
    j["heading_change_deg"] = num(g.heading_change_deg);
    return j;
}

}  // namespace exoguard::validation
