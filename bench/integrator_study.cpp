// ExoGuard's fast path: which exo anchor and which integrator, measured on the human with the
// sagittal exo. Accuracy: 2 s of standing (PdHoldController) with a 100 N, 0.2 s forward push,
// against RK-Merson at accuracy 1e-8 (constraint tolerance 1e-10) with the same anchor.
// Stability: 10 s of the peer benchmark's squat. Speed: steps/s of both, median of the rounds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/engines.h"
#include "bench/integrator_study.h"
#include "controllers/pd_hold_controller.h"
#include "controllers/rollout.h"
#include "model/simulation.h"

namespace exoguard::bench {

namespace {

struct Trajectory {
    std::vector<SimTK::Vec3> p_GP;      // pelvis origin each control step
    std::vector<Array23> q;             // coordinates each control step
    double wall = 0;
    long long steps = 0;
    bool ok = true;
    double max_constraint_violation = 0;
    std::string message;
};

Trajectory runPushTrial(const model::HumanDescription& human, const model::ModelConfig& cfg, double duration) {
    model::HumanExoSystem sys(human, cfg);
    const SimTK::State s0 = sys.makeDefaultState();
    std::array<double, controllers::kNumActuated> pose;
    sys.getCoordinateValues(s0, pose.data());
    controllers::PdHoldController ctrl(controllers::defaultPdGains(), pose);
    model::Simulation sim(sys);
    sim.initialize(s0);
    model::Push push;
    push.magnitude = 100;
    push.direction = 0;
    push.start = 0.5;
    push.duration = 0.2;
    Trajectory tr;
    controllers::RolloutOptions o;
    o.duration = duration;
    o.pushes = {push};
    o.record = false;
    o.read_sensors = false;
    o.stop_on_fall = false;  // the study compares trajectories, fallen or not
    const auto t0 = std::chrono::steady_clock::now();
    const controllers::RolloutResult r =
        controllers::runRollout(sim, ctrl, nullptr, o, [&](const controllers::ControlStep&, const controllers::StepReport&) {
            const SimTK::State& s = sim.getState();
            tr.p_GP.push_back(sys.getPelvis().getBodyOriginLocation(s));
            Array23 q;
            sys.getCoordinateValues(s, q.data());
            tr.q.push_back(q);
            ++tr.steps;
            return controllers::MonitorVerdict::kContinue;
        });
    if (r.diverged) {
        tr.ok = false;
        tr.message = r.divergence;
    }
    tr.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Constraint violation at the recorded end state (cheap; sampled outside the timing).
    if (tr.ok) tr.max_constraint_violation = sys.calcConstraintViolation(sim.getState());
    return tr;
}

struct Variant {
    std::string name;
    model::IntegratorConfig integrator;
};

double maxPelvisError(const Trajectory& a, const Trajectory& b) {
    double e = 0;
    for (std::size_t k = 0; k < std::min(a.p_GP.size(), b.p_GP.size()); ++k) e = std::max(e, (a.p_GP[k] - b.p_GP[k]).norm());
    return a.ok && b.ok ? e : INFINITY;
}

// Which forces keep semi-explicit Euler from a 1 ms sub-step: the push trial at 1 ms against its
// own tight reference, with the velocity-stiff terms softened one at a time (friction's
// transition velocity 0.1 -> 1 m/s, the ankle inversion's joint damping 5 -> 0 N m s/rad). These
// change the model; they are a diagnosis, not candidates.
nlohmann::json subStepLimits(const BenchSetup& setup, double trialSeconds, bool json) {
    struct Change { const char* name; double vt; bool ankleDamping; };
    const Change changes[] = {{"model_as_is", 0.1, true}, {"friction_transition_1_m_per_s", 1.0, true},
                              {"no_ankle_inversion_damping", 0.1, false}, {"both", 1.0, false}};
    nlohmann::json out;
    for (const Change& c : changes) {
        model::HumanDescription human = setup.human;
        if (!c.ankleDamping)
            for (auto& b : human.bodies)
                for (auto& q : b.coordinates)
                    if (q.name.rfind("ankle_inversion", 0) == 0) q.damping = 0;
        model::ModelConfig cfg;
        cfg.exo = setup.exo;
        cfg.exo.variant = model::ExoVariant::Sagittal;
        cfg.contact.transition_velocity = c.vt;
        model::ModelConfig rc = cfg;
        rc.integrator.kind = model::IntegratorKind::RungeKuttaMerson;
        rc.integrator.accuracy = 1e-8;
        rc.integrator.constraint_tolerance = 1e-10;
        const Trajectory ref = runPushTrial(human, rc, trialSeconds);
        nlohmann::json& j = out[c.name];
        for (double h : {0.0005, 0.001}) {
            cfg.integrator.substep = h;
            const double e = maxPelvisError(runPushTrial(human, cfg, trialSeconds), ref);
            j[fmt::format("semi_explicit_euler_{}ms_max_pelvis_error_m", h * 1e3)] = e;
            if (!json) fmt::print("sub-step limit: {:<30} semi-explicit Euler {} ms: max pelvis error {:9.2e} m\n", c.name, h * 1e3, e);
        }
    }
    return out;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v[v.size() / 2];
}

}  // namespace

int runIntegratorStudy(bool json, int rounds) {
    MotionSpec motion;
    const BenchSetup setup = makeBenchSetup(motion);
    auto fixed = [](double h) {
        model::IntegratorConfig c;
        c.kind = model::IntegratorKind::SemiExplicitEuler;
        c.substep = h;
        return c;
    };
    auto adaptive = [](model::IntegratorKind k, double acc) {
        model::IntegratorConfig c;
        c.kind = k;
        c.accuracy = acc;
        return c;
    };
    auto implicitDamping = [](double h) {
        model::IntegratorConfig c;
        c.kind = model::IntegratorKind::ImplicitDampingEuler;
        c.substep = h;
        return c;
    };
    const std::vector<Variant> variants = {
        {"semi_explicit_euler_0.25ms", fixed(0.00025)},
        {"semi_explicit_euler_0.5ms", fixed(0.0005)},
        {"semi_explicit_euler_1ms", fixed(0.001)},
        {"semi_explicit_euler_2ms", fixed(0.002)},
        {"implicit_damping_euler_0.5ms", implicitDamping(0.0005)},
        {"implicit_damping_euler_1ms", implicitDamping(0.001)},
        {"implicit_damping_euler_2ms", implicitDamping(0.002)},
        {"runge_kutta_merson_1e-3", adaptive(model::IntegratorKind::RungeKuttaMerson, 1e-3)},
        {"runge_kutta_merson_1e-4", adaptive(model::IntegratorKind::RungeKuttaMerson, 1e-4)},
        {"cpodes_1e-3", adaptive(model::IntegratorKind::CPodes, 1e-3)},
        {"cpodes_1e-4", adaptive(model::IntegratorKind::CPodes, 1e-4)},
    };
    const std::pair<const char*, model::PelvisAnchor> anchors[] = {
        {"weld_constraint", model::PelvisAnchor::WeldConstraint}, {"rigid_mount", model::PelvisAnchor::RigidMount}};
    const double trialSeconds = 2.0;
    nlohmann::json out;
    out["task_accuracy"] = "2 s standing, PdHoldController, push 100 N forward at 0.5 s for 0.2 s; human + sagittal exo";
    out["task_stability"] = fmt::format("{} s of the peer benchmark squat (knee amplitude {} rad, {} Hz)",
                                        motion.duration, motion.knee_amplitude, motion.squat_frequency);
    out["reference"] = "runge_kutta_merson accuracy 1e-8, constraint tolerance 1e-10, same anchor";
    std::vector<Trajectory> refs;
    for (const auto& [aname, anchor] : anchors) {
        model::ModelConfig cfg;
        cfg.exo = setup.exo;
        cfg.exo.variant = model::ExoVariant::Sagittal;
        cfg.exo.anchor = anchor;
        cfg.integrator = adaptive(model::IntegratorKind::RungeKuttaMerson, 1e-8);
        cfg.integrator.constraint_tolerance = 1e-10;
        refs.push_back(runPushTrial(setup.human, cfg, trialSeconds));
        const Trajectory& ref = refs.back();
        out[aname]["reference_wall_s"] = ref.wall;
        out[aname]["reference_ok"] = ref.ok;
        out[aname]["reference_final_pelvis_m"] = {ref.p_GP.back()[0], ref.p_GP.back()[1], ref.p_GP.back()[2]};
        if (!json)
            fmt::print(stderr, "reference {}: {:.1f} s wall, {}, final pelvis ({:.4f}, {:.4f}, {:.4f})\n", aname, ref.wall,
                       ref.ok ? "ok" : ref.message, ref.p_GP.back()[0], ref.p_GP.back()[1], ref.p_GP.back()[2]);
    }
    {   // The two anchors are the same mechanics: their references should agree.
        double dp = 0;
        for (std::size_t k = 0; k < std::min(refs[0].p_GP.size(), refs[1].p_GP.size()); ++k)
            dp = std::max(dp, (refs[0].p_GP[k] - refs[1].p_GP[k]).norm());
        out["reference_weld_vs_rigid_max_pelvis_diff_m"] = dp;
    }
    for (std::size_t ai = 0; ai < 2; ++ai) {
        const auto& [aname, anchor] = anchors[ai];
        const Trajectory& ref = refs[ai];
        for (const Variant& v : variants) {
            model::ModelConfig cfg;
            cfg.exo = setup.exo;
            cfg.exo.variant = model::ExoVariant::Sagittal;
            cfg.exo.anchor = anchor;
            cfg.integrator = v.integrator;
            std::vector<double> pushRates, squatRates;
            double errP = 0, errQ = 0, cviol = 0, errPEnd = NAN;
            bool pushOk = true, squatOk = true;
            double squatPelvis = NAN;
            std::string msg;
            SimbodyOptions so;
            so.variant = model::ExoVariant::Sagittal;
            so.anchor = anchor;
            so.integrator = v.integrator;
            auto squat = makeSimbodyEngine(setup, so);
            for (int r = 0; r < rounds; ++r) {
                const Trajectory tr = runPushTrial(setup.human, cfg, trialSeconds);
                pushRates.push_back(tr.steps / tr.wall);
                pushOk = pushOk && tr.ok;
                if (!tr.ok) msg = tr.message;
                cviol = std::max(cviol, tr.max_constraint_violation);
                for (std::size_t k = 0; k < std::min(tr.p_GP.size(), ref.p_GP.size()); ++k) {
                    errP = std::max(errP, (tr.p_GP[k] - ref.p_GP[k]).norm());
                    for (int i = 0; i < kNumActuated; ++i) errQ = std::max(errQ, std::abs(tr.q[k][i] - ref.q[k][i]));
                }
                if (tr.ok && tr.p_GP.size() == ref.p_GP.size()) errPEnd = (tr.p_GP.back() - ref.p_GP.back()).norm();
                if (r > 0) continue;  // the 10 s squat once: it is deterministic, and slow for CPodes 1e-4
                squat->reset();
                const long long n = std::llround(motion.duration / motion.control_interval);
                long long done = 0;
                const auto t0 = std::chrono::steady_clock::now();
                for (; done < n; ++done)
                    if (!squat->step()) break;
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                squatRates.push_back(done / wall);
                squatOk = squatOk && done == n && squat->pelvisHeight() > 0.6;
                squatPelvis = squat->pelvisHeight();
            }
            nlohmann::json& j = out[aname][v.name];
            j["push_trial_ok"] = pushOk;
            if (!msg.empty()) j["push_trial_message"] = msg;
            j["max_pelvis_error_m"] = errP;
            j["max_joint_error_rad"] = errQ;
            j["final_pelvis_error_m"] = errPEnd;
            j["final_constraint_violation"] = cviol;
            j["push_trial_steps_per_s"] = median(pushRates);
            j["squat_10s_standing"] = squatOk;
            j["squat_10s_pelvis_height_m"] = squatPelvis;
            j["squat_steps_per_s"] = median(squatRates);
            if (!json)
                fmt::print("{:<16} {:<29} push {:<4} pelvis err {:9.2e} m (end {:9.2e})  joint err {:9.2e} rad  {:7.0f} steps/s | "
                           "squat {:<4} pelvis {:.3f} m {:7.0f} steps/s\n",
                           aname, v.name, pushOk ? "ok" : "FAIL", errP, errPEnd, errQ, median(pushRates), squatOk ? "ok" : "FAIL",
                           squatPelvis, median(squatRates));
        }
    }
    out["sub_step_limits"] = subStepLimits(setup, trialSeconds, json);
    if (json) std::cout << out.dump(2) << "\n";
    return 0;
}

}  // namespace exoguard::bench
