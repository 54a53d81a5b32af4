#include "cli/rollout_trial.h"

#include <cmath>

#include "validation/gait_events.h"

namespace exoguard::cli {

validation::GaitTrial makeSizedGaitTrial(const model::HumanExoSystem& sys, int n, const std::string& name) {
    validation::GaitTrial t;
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

validation::GaitTrial makeRolloutGaitTrial(const model::HumanExoSystem& sys, const controllers::RolloutResult& r,
                                           const std::vector<model::Push>& pushes, const std::string& name) {
    const int n = static_cast<int>(r.steps.size());
    validation::GaitTrial t = makeSizedGaitTrial(sys, n, name);
    const auto& coords = sys.getCoordinates();
    auto put = [](Eigen::Matrix3Xd& m, int i, const SimTK::Vec3& v) { m.col(i) << v[0], v[1], v[2]; };
    for (int i = 0; i < n; ++i) {
        const auto& s = r.steps[i];
        t.time(i) = s.t;
        for (int k = 0; k < model::HumanExoSystem::kNumActuated; ++k) {
            t.q[coords[k].name](i) = s.q[k];
            // The servo torque is the net joint moment the controller applied (the passive joint
            // damping and limit forces come on top of it in the model).
            t.tau[coords[k].name](i) = s.tau[k];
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

nlohmann::json calcGaitStatistics(const validation::GaitTrial& t) {
    nlohmann::json j;
    std::array<validation::FootEvents, 2> ev{validation::detectFootEvents(t, validation::Side::Left),
                                            validation::detectFootEvents(t, validation::Side::Right)};
    // Steps: every heel strike of one foot after one of the other.
    struct Strike { double t; int side; double x; };
    std::vector<Strike> strikes;
    auto heelX = [&](int side, double time) {
        const auto& tt = t.time;
        int i = 0;
        while (i + 1 < tt.size() && tt(i) < time) ++i;
        return t.feet[side].p_GHeel(0, i);
    };
    for (int side = 0; side < 2; ++side)
        for (double hs : ev[side].heel_strike) strikes.push_back({hs, side, heelX(side, hs)});
    std::sort(strikes.begin(), strikes.end(), [](const Strike& a, const Strike& b) { return a.t < b.t; });
    std::array<std::vector<double>, 2> stepLength, stepTime;
    for (std::size_t k = 1; k < strikes.size(); ++k) {
        if (strikes[k].side == strikes[k - 1].side) continue;
        // Step length: heel to heel, fore-aft, at the heel strike.
        stepLength[strikes[k].side].push_back(strikes[k].x - heelX(1 - strikes[k].side, strikes[k].t));
        stepTime[strikes[k].side].push_back(strikes[k].t - strikes[k - 1].t);
    }
    auto mean = [](const std::vector<double>& v) {
        if (v.empty()) return std::nan("");
        double s = 0;
        for (double x : v) s += x;
        return s / v.size();
    };
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    const int n = static_cast<int>(t.time.size());
    j["speed_mps"] = n > 1 ? num((t.p_GCom(0, n - 1) - t.p_GCom(0, 0)) / (t.time(n - 1) - t.time(0))) : nullptr;
    const int steps = static_cast<int>(stepTime[0].size() + stepTime[1].size());
    const double span = strikes.size() > 1 ? strikes.back().t - strikes.front().t : 0;
    j["steps"] = steps;
    j["cadence_steps_per_min"] = span > 0 ? num(60.0 * (strikes.size() - 1) / span) : nullptr;
    j["step_length_left_m"] = num(mean(stepLength[0]));
    j["step_length_right_m"] = num(mean(stepLength[1]));
    j["step_time_left_s"] = num(mean(stepTime[0]));
    j["step_time_right_s"] = num(mean(stepTime[1]));
    j["step_length_symmetry"] = num(mean(stepLength[0]) / mean(stepLength[1]));
    j["step_time_symmetry"] = num(mean(stepTime[0]) / mean(stepTime[1]));
    return j;
}

}  // namespace exoguard::cli
