// exoguard_peer_bench: the same human, contact and PD stand-and-squat motion in Simbody
// (ExoGuard), DART 6.12 and MuJoCo 2.2, round-robin in one process, single thread; and with
// --integrators, ExoGuard's own integrator and exo-anchor variants against a tight reference.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench/engines.h"
#include "bench/integrator_study.h"

namespace exoguard::bench {

extern std::string g_dartCollisionDetector;

namespace {

struct RunResult {
    double steps_per_s = 0;
    double pelvis_height = 0;
    double sim_time = 0;
    bool completed = false;
    double exo_constraint_error = 0;
};

RunResult timeRun(Engine& e, const MotionSpec& m) {
    e.reset();
    const long long n = std::llround(m.duration / m.control_interval);
    long long done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (; done < n; ++done)
        if (!e.step()) break;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {done / wall, e.pelvisHeight(), e.time(), done == n, e.exoConstraintError()};
}

struct Stats {
    double median, min, max;
};
Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v.front(), v.back()};
}

int runPeers(const MotionSpec& motion, int rounds, model::PelvisAnchor anchor, const model::IntegratorConfig& integrator,
             bool json, double minPelvis) {
    const BenchSetup setup = makeBenchSetup(motion);
    const char* variants[2] = {"human", "human_exo"};
    const char* engineNames[3] = {"exoguard", "dart", "mujoco"};
    std::unique_ptr<Engine> engines[2][3];
    for (int v = 0; v < 2; ++v) {
        SimbodyOptions so;
        so.variant = v ? model::ExoVariant::Sagittal : model::ExoVariant::None;
        so.anchor = anchor;
        so.integrator = integrator;
        engines[v][0] = makeSimbodyEngine(setup, so);
        engines[v][1] = makeDartEngine(setup, v == 1);
        engines[v][2] = makeMujocoEngine(setup, v == 1);
    }
    std::map<std::string, std::vector<double>> rates;
    std::map<std::string, RunResult> last;
    for (int r = 0; r < rounds; ++r)
        for (int v = 0; v < 2; ++v)
            for (int k = 0; k < 3; ++k) {
                const int e = (k + r) % 3;  // rotate which engine goes first
                const std::string key = fmt::format("{}_{}", engineNames[e], variants[v]);
                const RunResult res = timeRun(*engines[v][e], motion);
                rates[key].push_back(res.steps_per_s);
                last[key] = res;
                if (!json)
                    fmt::print(stderr, "round {} {:<20} {:>9.0f} steps/s  pelvis {:.3f} m  exo constraint error {:.1e}{}\n",
                               r + 1, key, res.steps_per_s, res.pelvis_height, res.exo_constraint_error,
                               res.completed ? "" : "  (STOPPED EARLY)");
            }
    nlohmann::json j;
    bool allStanding = true;
    for (int v = 0; v < 2; ++v)
        for (int e = 0; e < 3; ++e) {
            const std::string key = fmt::format("{}_{}", engineNames[e], variants[v]);
            const Stats s = stats(rates[key]);
            j[key + "_steps_per_s"] = s.median;
            j[key + "_steps_per_s_min"] = s.min;
            j[key + "_steps_per_s_max"] = s.max;
            const RunResult& lr = last[key];
            j[key + "_pelvis_height_m"] = lr.completed ? lr.pelvis_height : -1.0;
            allStanding = allStanding && lr.completed && lr.pelvis_height > minPelvis;
        }
    const double sbExo = j["exoguard_human_exo_steps_per_s"], dartExo = j["dart_human_exo_steps_per_s"],
                 mjExo = j["mujoco_human_exo_steps_per_s"];
    j["ratio_vs_dart"] = sbExo / dartExo;
    j["ratio_vs_mujoco"] = sbExo / mjExo;
    if (json) {
        std::cout << j.dump(2) << "\n";
    } else {
        fmt::print("Same run, single thread, {} rounds x {} s, median steps/s (min, max), pelvis height at the end:\n",
                   rounds, motion.duration);
        for (int v = 0; v < 2; ++v)
            for (int e = 0; e < 3; ++e) {
                const std::string key = fmt::format("{}_{}", engineNames[e], variants[v]);
                fmt::print("  {:<20} {:>9.0f} ({:.0f}, {:.0f})  {:.3f} m   {}\n", key, j[key + "_steps_per_s"].get<double>(),
                           j[key + "_steps_per_s_min"].get<double>(), j[key + "_steps_per_s_max"].get<double>(),
                           j[key + "_pelvis_height_m"].get<double>(), engines[v][e]->describe());
            }
        fmt::print("ratio_vs_dart   (human with exo) {:.3f}  (goal >= 1.5)\n", j["ratio_vs_dart"].get<double>());
        fmt::print("ratio_vs_mujoco (human with exo) {:.3f}  (goal >= 0.5)\n", j["ratio_vs_mujoco"].get<double>());
    }
    if (!allStanding) {
        fmt::print(stderr, "peer bench: a model did not finish standing (pelvis above {} m): the comparison is not "
                           "of a working simulation\n", minPelvis);
        return 1;
    }
    return 0;
}

}  // namespace

}  // namespace exoguard::bench

int main(int argc, char** argv) {
    using namespace exoguard::bench;
    CLI::App app{"exoguard_peer_bench: ExoGuard (Simbody) against DART 6.12 and MuJoCo 2.2 on the same human, "
                 "contact and PD stand-and-squat motion; --integrators: ExoGuard's integrator/anchor study"};
    bool json = false, integrators = false;
    int rounds = 3;
    MotionSpec motion;
    std::string anchor = exoguard::model::toString(exoguard::model::ExoConfig{}.anchor), mjcfOut;
    double minPelvis = 0.6;
    app.add_flag("--json", json, "Machine-readable output on stdout");
    app.add_option("--rounds", rounds, "Round-robin rounds (each runs every engine and variant once)")
        ->check(CLI::Range(1, 50))->capture_default_str();
    app.add_option("--seconds", motion.duration, "Simulated seconds per run")->check(CLI::Range(0.01, 600.0))->capture_default_str();
    app.add_option("--squat-amplitude", motion.knee_amplitude, "Peak knee flexion of the squat [rad] (hip, ankle: half)")
        ->check(CLI::Range(0.0, 1.5))->capture_default_str();
    app.add_option("--balance-k", motion.balance_k_tilt, "Ankle balance stiffness on pelvis tilt [N m/rad]")
        ->check(CLI::Range(0.0, 1e5))->capture_default_str();
    app.add_option("--balance-c", motion.balance_c_tilt, "Ankle balance damping on pelvis tilt rate [N m s/rad]")
        ->check(CLI::Range(0.0, 1e4))->capture_default_str();
    app.add_option("--anchor", anchor, "ExoGuard exo anchor: rigid_mount or weld_constraint (default: the model's)")
        ->check(CLI::IsMember({"weld_constraint", "rigid_mount"}))->capture_default_str();
    std::string integrator = "semi_explicit_euler";
    double substep = exoguard::model::IntegratorConfig{}.substep;
    app.add_option("--integrator", integrator,
                   "ExoGuard's fixed-step integrator: semi_explicit_euler (the model's default) or implicit_damping_euler")
        ->check(CLI::IsMember({"semi_explicit_euler", "implicit_damping_euler"}))->capture_default_str();
    app.add_option("--substep", substep, "ExoGuard's sub-step [s]; must divide the 2 ms control interval")
        ->check(CLI::Range(1e-5, 0.002))->capture_default_str();
    app.add_option("--dart-collision", g_dartCollisionDetector, "DART collision detector: dart or fcl")
        ->check(CLI::IsMember({"dart", "fcl"}))->capture_default_str();
    app.add_option("--write-mjcf", mjcfOut, "Write the generated MJCF (human with exo) to this file and exit");
    app.add_flag("--integrators", integrators, "Simbody integrator and exo-anchor study instead of the peer comparison");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        if (!mjcfOut.empty()) {
            std::ofstream(mjcfOut) << makeMjcf(makeBenchSetup(motion), true);
            return 0;
        }
        if (integrators) return runIntegratorStudy(json, rounds);
        exoguard::model::ModelConfig mc;
        mc.integrator.kind = integrator == "implicit_damping_euler" ? exoguard::model::IntegratorKind::ImplicitDampingEuler
                                                                    : exoguard::model::IntegratorKind::SemiExplicitEuler;
        mc.integrator.substep = substep;
        exoguard::model::validate(mc);  // the sub-step must divide the control interval
        return runPeers(motion, rounds, exoguard::model::parsePelvisAnchor(anchor, "--anchor"), mc.integrator, json,
                        minPelvis);
    } catch (const std::exception& e) {
        fmt::print(stderr, "exoguard_peer_bench: {}\n", e.what());
        return 2;
    }
}
