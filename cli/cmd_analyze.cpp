// exoguard analyze floquet: orbital stability of a walking controller — the fixed point of the
// stride-to-stride (Poincaré) map by KINSOL and its Floquet multipliers (validation/floquet.h).
#include <array>
#include <random>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/human_profile_flag.h"
#include "cli/model_setup.h"
#include "cli/policy_setup.h"
#include "controllers/clip_tracking_controller.h"
#include "controllers/rollout.h"
#include "tasks/walk/walk_task.h"
#include "tasks/walk/walker_scene.h"
#include "config/input_error.h"
#include "model/reference_motion.h"
#include "model/simulation.h"
#include "numerics/floquet.h"
#include "numerics/poincare_fit.h"

namespace exoguard::cli {

namespace {

struct FloquetFlags {
    std::string policy, system = "human";
    bool json = false;
    int max_iterations = 10, jacobian_update_interval = 1;
    double residual_tolerance = 1e-4, max_stride_time = 3.0;
    std::string model_file;  ///< empty: the kima port
    HumanProfileFlag profile;
    std::string method = "fixed_point";  ///< fixed_point (KINSOL) or fit (a Poincaré map fitted to strides)
    int strides = 120;                   ///< fit: strides fitted
    double push_N = 20;                  ///< fit: the small random push of each stride [N]
    unsigned long long seed = 1;
};

/// The stride maps' Poincaré section, right heel strike: the right vertical GRF rising through 5 %
/// of body weight after a swing below 3 %. Fed the state after every control step.
class RightHeelStrike {
public:
    RightHeelStrike(const model::HumanExoSystem& sys, const SimTK::State& start)
        : m_sys(sys), m_weight(sys.getHumanMass() * 9.81), m_force(rightVerticalForce(start)) {}
    /// Where in the last control step the section was crossed, as the share a in (0, 1] of the step
    /// (linear in the force), or a negative number when it was not; a crossing ends the swing.
    double update(const SimTK::State& s) {
        const double previous = m_force;
        m_force = rightVerticalForce(s);
        if (m_force < 0.03 * m_weight) m_swung = true;
        if (!(m_swung && previous < 0.05 * m_weight && m_force >= 0.05 * m_weight)) return -1;
        m_swung = false;
        return (0.05 * m_weight - previous) / (m_force - previous);
    }
    double getForceInBodyWeights() const { return m_force / m_weight; }  ///< after the last update
    bool hasSwung() const { return m_swung; }

private:
    double rightVerticalForce(const SimTK::State& s) const { return m_sys.calcFootGroundForces(s)[1][1]; }
    const model::HumanExoSystem& m_sys;
    double m_weight, m_force;
    bool m_swung = false;
};

/// The data-driven estimate (numerics/poincare_fit.h): the walker walks on, nudged once a stride by
/// a small push of random direction (20 N for 0.1 s by default: a 0.03 m/s velocity change, a
/// tenth of what it recovers from), and the sagittal state of both legs (hip, knee and ankle angles
/// and speeds, 12 values) is kept at every right heel strike (as HumanStrideMap detects it). The
/// first 5 strides are left out (the start's transient).
nlohmann::json fitWalkerPoincareMap(const model::HumanExoSystem& sys, controllers::HumanController& walker,
                                    const SimTK::State& start, double period, int strides, double pushN,
                                    unsigned long long seed) {
    constexpr int kWarmup = 5;
    const char* names[3] = {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"};
    std::vector<int> idx;
    std::vector<std::string> stateNames;
    for (const char* side : {"_l", "_r"})
        for (int j = 0; j < 3; ++j) {
            idx.push_back(sys.findCoordinate(std::string(names[j]) + side));
            stateNames.push_back(std::string(names[j]) + side);
        }
    for (int i = 0; i < 6; ++i) stateNames.push_back(stateNames[i] + "_speed");
    auto sagittal = [&](const SimTK::State& s) {
        std::array<double, 23> q{}, u{};
        sys.getCoordinateValues(s, q.data());
        sys.getCoordinateSpeeds(s, u.data());
        std::vector<double> x;
        for (int i : idx) x.push_back(q[i]);
        for (int i : idx) x.push_back(u[i]);
        return x;
    };
    model::Simulation sim(sys);
    sim.initialize(start);
    controllers::RolloutOptions ro;
    ro.duration = (strides + kWarmup + 5) * period * 1.5;
    ro.record = false;
    ro.read_sensors = false;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (double t = 1.0; t < ro.duration; t += period) {
        model::Push p;
        p.magnitude = pushN;
        p.direction = (2 * u01(rng) - 1) * SimTK::Pi;
        p.start = t + 0.5 * period * u01(rng);
        p.duration = 0.1;
        ro.pushes.push_back(p);
    }
    RightHeelStrike section(sys, sim.getState());
    std::vector<double> prev = sagittal(sim.getState());
    std::vector<std::vector<double>> sections;
    int seen = 0;
    const auto onStep = [&](const controllers::ControlStep&, const controllers::StepReport& report) {
        if (report.fall.fell) return controllers::MonitorVerdict::kStop;
        const SimTK::State& s = sim.getState();
        std::vector<double> cur = sagittal(s);
        const double a = section.update(s);
        if (a >= 0) {
            std::vector<double> x(cur.size());
            for (std::size_t i = 0; i < x.size(); ++i) x[i] = prev[i] + a * (cur[i] - prev[i]);
            if (seen++ >= kWarmup) sections.push_back(std::move(x));
        }
        prev = std::move(cur);
        return static_cast<int>(sections.size()) > strides ? controllers::MonitorVerdict::kStop
                                                           : controllers::MonitorVerdict::kContinue;
    };
    const controllers::RolloutResult r = controllers::runRollout(sim, walker, nullptr, ro, onStep);
    nlohmann::json j;
    j["method"] = "a linear Poincare map fitted to strides (Hurmuzlu & Basdogan 1994; Dingwell & Kang 2007)";
    j["section"] = "right heel strike (right vertical GRF rising through 5 % of body weight after a swing below 3 %)";
    j["state"] = stateNames;
    j["push_each_stride_N"] = pushN;
    j["push_duration_s"] = 0.1;
    j["seed"] = seed;
    j["strides_requested"] = strides;
    j["crossings"] = sections.size();
    if (r.fell || r.diverged || static_cast<int>(sections.size()) < static_cast<int>(stateNames.size()) + 2) {
        j["periodic_orbit_found"] = false;
        j["message"] = r.fell ? fmt::format("the walker fell at t = {:.2f} s ({}) after {} crossings", r.fall_time,
                                            r.fall_reason, sections.size())
                       : r.diverged ? "the simulation diverged: " + r.divergence
                                    : fmt::format("only {} crossings: too few to fit {} states", sections.size(),
                                                  stateNames.size());
        j["max_floquet_multiplier"] = nullptr;
        return j;
    }
    const validation::PoincareFit fit = validation::fitPoincareMap(sections);
    j.update(validation::toJson(fit));
    j["periodic_orbit_found"] = true;
    j["message"] = fmt::format("fitted on {} stride pairs", fit.pairs);
    return j;
}

/// The human's stride map: Poincaré section at right heel strike (right vertical GRF rising through
/// 5 % of body weight after a swing below 3 %). State (58): pelvis body-fixed X-Y-Z angles (3),
/// pelvis height and lateral position (2), the 23 coordinates, pelvis angular and linear velocity in
/// G (6), the 23 speeds, and the controller's clip phase (s, its time modulo the clip period; the
/// controllers are time-indexed). The forward position is left out (it grows stride by stride).
/// The state at the crossing is interpolated linearly between the two control steps around it.
/// Controllers are reset at the start of each evaluation (the policy's latency line starts full of
/// the start state): the map is that of the controller restarted at the section.
class HumanStrideMap {
public:
    HumanStrideMap(const model::HumanExoSystem& sys, const model::ReferenceMotion& ref,
                   std::function<std::unique_ptr<controllers::HumanController>()> make, double max_time)
        : m_sys(sys), m_ref(ref), m_make(std::move(make)), m_maxTime(max_time) {}

    static constexpr int kN = 5 + 23 + 6 + 23 + 1;

    std::vector<double> encode(const SimTK::State& s) const {
        std::vector<double> x;
        const SimTK::Transform X_GP = m_sys.getPelvis().getBodyTransform(s);
        const SimTK::Vec3 a = X_GP.R().convertRotationToBodyFixedXYZ();
        x.insert(x.end(), {a[0], a[1], a[2], X_GP.p()[1], X_GP.p()[2]});
        std::array<double, 23> q{}, u{};
        m_sys.getCoordinateValues(s, q.data());
        m_sys.getCoordinateSpeeds(s, u.data());
        x.insert(x.end(), q.begin(), q.end());
        const SimTK::SpatialVec V = m_sys.getPelvis().getBodyVelocity(s);
        x.insert(x.end(), {V[0][0], V[0][1], V[0][2], V[1][0], V[1][1], V[1][2]});
        x.insert(x.end(), u.begin(), u.end());
        x.push_back(std::fmod(s.getTime(), m_ref.getPeriod()));
        return x;
    }

    SimTK::State decode(const std::vector<double>& x) const {
        SimTK::State s = m_sys.makeDefaultState();
        const SimTK::Rotation R(SimTK::BodyRotationSequence, x[0], SimTK::XAxis, x[1], SimTK::YAxis, x[2], SimTK::ZAxis);
        const SimTK::Transform X_GP(R, SimTK::Vec3(0, x[3], x[4]));
        const SimTK::SpatialVec V(SimTK::Vec3(x[28], x[29], x[30]), SimTK::Vec3(x[31], x[32], x[33]));
        m_sys.setHumanState(s, X_GP, V, &x[5], &x[34]);
        s.setTime(x[57]);
        m_sys.getSystem().realize(s, SimTK::Stage::Velocity);
        return s;
    }

    /// Simulates from @p s until the next right heel strike; writes the state there into y.
    /// @throws StrideFailure for a fall, a divergence or no heel strike within max_time.
    void run(const SimTK::State& start, std::vector<double>& y, double* t_cross = nullptr) const {
        auto human = m_make();
        model::Simulation sim(m_sys);
        sim.initialize(start);
        bool crossed = false;
        std::vector<double> prev = encode(sim.getState());
        RightHeelStrike section(m_sys, sim.getState());
        const double t0 = start.getTime();
        double fMin = section.getForceInBodyWeights(), fMax = fMin;
        auto forces = [&]() {
            return fmt::format("right vertical GRF {:.2f}..{:.2f} body weights so far, {}", fMin, fMax,
                               section.hasSwung() ? "a swing seen" : "no swing yet");
        };
        controllers::RolloutOptions ro;
        ro.duration = m_maxTime;
        ro.record = false;
        ro.read_sensors = false;
        const auto onStep = [&](const controllers::ControlStep&, const controllers::StepReport& report) {
            if (report.fall.fell) return controllers::MonitorVerdict::kStop;
            const SimTK::State& s = sim.getState();
            const double a = section.update(s);
            fMin = std::min(fMin, section.getForceInBodyWeights());
            fMax = std::max(fMax, section.getForceInBodyWeights());
            std::vector<double> cur = encode(s);
            if (a >= 0) {
                y.resize(kN);
                for (int i = 0; i < kN - 1; ++i) y[i] = prev[i] + a * (cur[i] - prev[i]);
                const double tc = s.getTime() - (1 - a) * sim.getControlInterval();
                // Phase: the start's plus the elapsed time, wrapped to the start's neighbourhood.
                y[kN - 1] = start.getTime() + std::remainder(tc - t0, m_ref.getPeriod());
                if (t_cross) *t_cross = tc;
                crossed = true;
                return controllers::MonitorVerdict::kStop;
            }
            prev = std::move(cur);
            return controllers::MonitorVerdict::kContinue;
        };
        const controllers::RolloutResult r = controllers::runRollout(sim, *human, nullptr, ro, onStep);
        if (r.diverged)
            throw validation::StrideFailure(fmt::format("the simulation diverged at t = {:.3f} s: {}", sim.getTime(),
                                                        r.divergence));
        if (r.fell)
            throw validation::StrideFailure(fmt::format("the walker fell at t = {:.3f} s ({:.3f} s after the section): {} ({})",
                                                        r.fall_time, r.fall_time - t0, r.fall_reason, forces()));
        if (crossed) return;
        throw validation::StrideFailure(fmt::format("no right heel strike within {} s of the section", m_maxTime));
    }

    validation::StrideMap getMap() const {
        return [this](const std::vector<double>& x, std::vector<double>& y) { run(decode(x), y); };
    }

    static std::vector<std::string> names(const model::HumanExoSystem& sys) {
        std::vector<std::string> n{"pelvis_angle_x", "pelvis_angle_y", "pelvis_angle_z", "pelvis_y", "pelvis_z"};
        for (const auto& c : sys.getCoordinates()) n.push_back(c.name);
        for (const char* v : {"pelvis_wx", "pelvis_wy", "pelvis_wz", "pelvis_vx", "pelvis_vy", "pelvis_vz"}) n.push_back(v);
        for (const auto& c : sys.getCoordinates()) n.push_back(c.name + "_speed");
        n.push_back("clip_phase");
        return n;
    }

private:
    const model::HumanExoSystem& m_sys;
    const model::ReferenceMotion& m_ref;
    std::function<std::unique_ptr<controllers::HumanController>()> m_make;
    double m_maxTime;
};

void print(const validation::OrbitAnalysis& a, const std::string& what, bool json) {
    nlohmann::json j = validation::toJson(a);
    j["system"] = what;
    if (json) {
        std::cout << j.dump(2) << "\n";
        return;
    }
    std::cout << what << ": " << a.message << "\n";
    if (a.found) {
        std::cout << fmt::format("max |Floquet multiplier| = {:.6g} ({})\n", a.fixed_point.max_multiplier_magnitude,
                                 a.fixed_point.max_multiplier_magnitude < 1 ? "orbitally stable" : "unstable");
        for (const auto& m : a.fixed_point.multipliers)
            std::cout << fmt::format("  {:+.6f} {:+.6f}i  |{:.6f}|\n", m.real(), m.imag(), std::abs(m));
    }
}

}  // namespace

Runner addAnalyzeCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("analyze", "Analyses of a walking controller");
    cmd->require_subcommand(1);
    auto* fl = cmd->add_subcommand("floquet", "Periodic gait (KINSOL fixed point of the stride map) and Floquet multipliers");
    auto f = std::make_shared<FloquetFlags>();
    fl->add_option("--policy", f->policy, "A trained walking policy directory; default: PD tracking of the clip");
    f->profile.add(*fl);
    fl->add_option("--system", f->system, "human, or rimless_wheel (a Simbody passive walker with a closed-form answer)")
        ->capture_default_str();
    fl->add_option("--max-iterations", f->max_iterations, "Newton iterations")->capture_default_str();
    fl->add_option("--jacobian-update-interval", f->jacobian_update_interval,
                   "Newton iterations between Jacobian updates")->capture_default_str();
    fl->add_option("--residual-tolerance", f->residual_tolerance, "max |P(x) - x| to accept (units of x)")->capture_default_str();
    fl->add_option("--max-stride-time", f->max_stride_time, "Longest stride allowed [s]")->capture_default_str();
    fl->add_option("--model", f->model_file, "Human model description (TOML, e.g. from exoguard scale); default: the kima port");
    fl->add_flag("--json", f->json, "JSON output");
    fl->add_option("--method", f->method,
                   "fixed_point: KINSOL's fixed point of the stride map and its Jacobian's eigenvalues; fit: a linear "
                   "Poincare map fitted to many strides of the walker nudged by small pushes, as on people")
        ->check(CLI::IsMember({"fixed_point", "fit"}))
        ->capture_default_str();
    fl->add_option("--strides", f->strides, "fit: strides to fit (>= 14)")->check(CLI::Range(14, 100000))->capture_default_str();
    fl->add_option("--push", f->push_N, "fit: the small push each stride [N], 0.1 s, random direction")
        ->check(CLI::Range(0.0, 200.0))
        ->capture_default_str();
    fl->add_option("--seed", f->seed, "fit: seed of the pushes' directions and times")->capture_default_str();
    return [f]() {
        validation::FixedPointOptions opt;
        opt.max_iterations = f->max_iterations;
        opt.jacobian_update_interval = f->jacobian_update_interval;
        opt.residual_tolerance = f->residual_tolerance;
        if (f->system == "rimless_wheel") {
            const validation::RimlessWheel wheel;
            opt.residual_tolerance = std::min(opt.residual_tolerance, 1e-9);
            opt.jacobian_relative_step = 1e-4;
            validation::OrbitAnalysis a = validation::analyzePeriodicOrbit(wheel.getMap(), {1.0}, opt);
            a.state_names = {"omega_after_impact"};
            print(a, fmt::format("rimless wheel (l 1 m, alpha 0.3, slope 0.08; closed form: omega* {:.9g}, multiplier {:.9g})",
                                 wheel.getFixedPointClosedForm(), wheel.getMultiplierClosedForm()), f->json);
            return a.found ? 0 : 1;
        }
        if (f->system != "human")
            throw InputError(fmt::format("--system '{}': expected human or rimless_wheel", f->system));
        // The walker's scene, or for the clip the default model and the clip posed on it.
        std::unique_ptr<learning::WalkerPolicy> walker;
        std::unique_ptr<learning::WalkerScene> scene;
        std::unique_ptr<model::HumanExoSystem> clipSystem;
        std::unique_ptr<model::ReferenceMotion> clipReference;
        learning::WalkerSceneOptions so;
        so.human_file = humanDescriptionFile(f->model_file);
        if (!f->policy.empty()) {
            walker = std::make_unique<learning::WalkerPolicy>(learning::loadWalkerPolicy(f->policy, f->profile.get()));
            scene = std::make_unique<learning::WalkerScene>(*walker, so);
        } else {
            model::ModelConfig clipConfig;
            if (auto p = f->profile.get()) clipConfig.human.profile = *p;
            clipSystem = std::make_unique<model::HumanExoSystem>(model::loadHumanDescription(so.human_file), clipConfig);
            clipReference = std::make_unique<model::ReferenceMotion>(
                model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), *clipSystem));
        }
        const model::HumanExoSystem& sys = scene ? scene->getSystem() : *clipSystem;
        const model::ReferenceMotion& ref = scene ? scene->getReference() : *clipReference;
        std::function<std::unique_ptr<controllers::HumanController>()> make;
        if (walker)
            make = [&]() -> std::unique_ptr<controllers::HumanController> { return scene->makeWalker(0.0); };
        else
            make = [&]() -> std::unique_ptr<controllers::HumanController> {
                return std::make_unique<controllers::ClipTrackingController>(ref, controllers::defaultPdGains());
            };
        const std::string what = walker ? "walking policy " + f->policy : "PD tracking of the reference clip";
        if (f->method == "fit") {
            auto controller = make();
            nlohmann::json j = fitWalkerPoincareMap(sys, *controller, model::makeReferenceStartState(sys, ref, 0.0),
                                                    ref.getPeriod(), f->strides, f->push_N, f->seed);
            j["system"] = what;
            if (f->json) std::cout << j.dump(2) << "\n";
            else fmt::print("{}: {}\n{}\n", what, j["message"].get<std::string>(),
                            j["periodic_orbit_found"].get<bool>()
                                ? fmt::format("max |Floquet multiplier| = {:.4g} (fit R^2 {:.3f})",
                                              j["max_floquet_multiplier"].get<double>(), j["r_squared"].get<double>())
                                : std::string());
            return j["periodic_orbit_found"].get<bool>() ? 0 : 1;
        }
        HumanStrideMap map(sys, ref, make, f->max_stride_time);
        // The first section crossing from the clip's first frame is the start of the search.
        SimTK::State s = model::makeReferenceStartState(sys, ref, 0.0);
        std::vector<double> x0;
        validation::OrbitAnalysis a;
        try {
            map.run(s, x0);
        } catch (const validation::StrideFailure& e) {
            a.message = std::string("no periodic orbit: the controller does not reach a first right heel strike "
                                    "from the clip's first frame: ") + e.what();
            print(a, what, f->json);
            return 1;
        }
        opt.jacobian_relative_step = 1e-4;
        a = validation::analyzePeriodicOrbit(map.getMap(), x0, opt);
        a.state_names = HumanStrideMap::names(sys);
        print(a, what, f->json);
        return a.found ? 0 : 1;
    };
}

}  // namespace exoguard::cli
