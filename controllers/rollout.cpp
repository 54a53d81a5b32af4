#include "controllers/rollout.h"

#include <chrono>
#include <cmath>
#include <optional>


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
                         const RolloutOptions& opt, const RolloutMonitor& monitor) {
    const auto wall0 = std::chrono::steady_clock::now();
    const model::HumanExoSystem& sys = sim.getModel();
    RolloutResult res;
    sim.setPushes(opt.pushes);
    std::optional<model::DeviceSensors> sensors;
    if (exo || opt.read_sensors) sensors.emplace(sys, opt.sensors, sim.getControlInterval());
    ControlStep step(sim, human);
    step.setSensors(sensors ? &*sensors : nullptr);
    if (exo)
        step.setDevice(exo);
    else if (sys.hasExo())
        step.holdExoTorques(std::vector<double>(sys.numExoActuators(), 0.0));  // a worn, unpowered exo
    step.reset(opt.reset_controllers);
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
        const StepReport& report = step.advance();
        for (double a : step.getAppliedExoTorques()) res.max_exo_torque = std::max(res.max_exo_torque, std::abs(a));
        if (report.diverged) {
            res.diverged = true;
            res.divergence = report.divergence;
            break;
        }
        const SimTK::State& after = sim.getState();
        if (opt.record) {
            res.steps.push_back(record(sys, after));
            res.max_constraint_violation = std::max(res.max_constraint_violation, res.steps.back().constraint_violation);
        }
        const bool stop = monitor && monitor(step, report) == MonitorVerdict::kStop;
        if (report.fall.fell && !res.fell) {
            res.fell = true;
            res.fall_time = after.getTime();
            res.fall_reason = report.fall.reason;
            if (opt.stop_on_fall) break;
        }
        if (stop) {
            res.stopped_by_monitor = true;
            break;
        }
    }
    res.control_steps = step.getStepCount();
    res.sim_seconds = sim.getTime() - t0;
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
}

}  // namespace exoguard::controllers
