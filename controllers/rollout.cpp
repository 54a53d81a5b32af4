#include "controllers/rollout.h"

#include <chrono>
#include <cmath>

#include "model/fall_detector.h"

namespace exoguard::controllers {

namespace {

RecordedStep record(const model::HumanExoSystem& sys, const SimTK::State& s) {
    RecordedStep r;
    r.t = s.getTime();
    sys.getCoordinateValues(s, r.q.data());
    sys.getCoordinateSpeeds(s, r.u.data());
    sys.calcJointTorques(s, r.tau.data());
    sys.calcPassiveJointTorques(s, r.tau_passive.data());
    r.exo_tau = sys.getExoTorques(s);
    r.p_GP = sys.getPelvis().getBodyOriginLocation(s);
    r.R_GP = sys.getPelvis().getBodyRotation(s);
    r.v_GP = sys.getPelvis().getBodyOriginVelocity(s);
    r.p_GCom = sys.calcHumanComPosition(s);
    r.v_GCom = sys.calcHumanComVelocity(s);
    r.F_foot = sys.calcFootGroundForces(s);
    for (int side = 0; side < 2; ++side) {
        const auto ht = sys.calcHeelAndToe(s, side);
        r.p_heel[side] = ht[0];
        r.p_toe[side] = ht[1];
    }
    r.constraint_violation = sys.calcConstraintViolation(s);
    return r;
}

}  // namespace

RolloutResult runRollout(model::Simulation& sim, HumanController& human, ExoController* exo,
                         const RolloutOptions& opt) {
    const auto wall0 = std::chrono::steady_clock::now();
    const model::HumanExoSystem& sys = sim.getModel();
    RolloutResult res;
    sim.setPushes(opt.pushes);
    if (opt.reset_controllers) human.reset(sys, sim.getState());
    model::DeviceSensors sensors(sys, opt.sensors, sim.getControlInterval());
    sensors.reset(sim.getState());
    if (exo && opt.reset_controllers) exo->reset();
    std::vector<model::JointCommand> commands;
    std::vector<double> exoTorques(sys.numExoActuators(), 0.0);
    std::vector<SimTK::Vec3> vStart(opt.pushes.size(), SimTK::Vec3(NAN));
    res.com_velocity_change.assign(opt.pushes.size(), NAN);
    const double t0 = sim.getTime();
    const long long nSteps = std::llround(opt.duration / sim.getControlInterval());
    if (opt.record) res.steps.push_back(record(sys, sim.getState()));
    for (long long n = 0; n < nSteps; ++n) {
        const SimTK::State& s = sim.getState();
        const double t = s.getTime();
        for (std::size_t k = 0; k < opt.pushes.size(); ++k) {
            const auto& p = opt.pushes[k];
            if (std::isnan(vStart[k][0]) && t >= p.start - 1e-9) vStart[k] = sys.calcHumanComVelocity(s);
            if (std::isnan(res.com_velocity_change[k]) && t >= p.start + p.duration - 1e-9 && !std::isnan(vStart[k][0]))
                res.com_velocity_change[k] = (sys.calcHumanComVelocity(s) - vStart[k]).norm();
        }
        human.compute(sys, s, commands);
        if (exo) exo->compute(sensors.getDelayed(), exoTorques);
        SimTK::State& cs = sim.updCommandState();
        sys.setJointCommands(cs, commands);
        if (sys.hasExo()) {
            const std::vector<double> applied = sys.setExoTorques(cs, exoTorques);
            for (double a : applied) res.max_exo_torque = std::max(res.max_exo_torque, std::abs(a));
        }
        if (sim.step() != model::StepStatus::Ok) {
            res.diverged = true;
            res.divergence = sim.getDivergenceMessage();
            break;
        }
        const SimTK::State& after = sim.getState();
        sensors.update(after);
        if (opt.record) {
            res.steps.push_back(record(sys, after));
            res.max_constraint_violation = std::max(res.max_constraint_violation, res.steps.back().constraint_violation);
        }
        const model::FallStatus fall = model::checkFall(sys, after);
        if (fall.fell && !res.fell) {
            res.fell = true;
            res.fall_time = after.getTime();
            res.fall_reason = fall.reason;
            if (opt.stop_on_fall) break;
        }
    }
    res.sim_seconds = sim.getTime() - t0;
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
}

}  // namespace exoguard::controllers
