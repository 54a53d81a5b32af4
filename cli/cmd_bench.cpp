// exoguard bench: simulation speed, single thread, median of several runs.
#include <algorithm>
#include <chrono>
#include <map>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "controllers/pd_hold_controller.h"
#include "controllers/rollout.h"
#include "rl/bench.h"
#include "tasks/falls/fall_predictor_training.h"
#include "config/data_paths.h"
#include "tasks/walk/walk_task.h"
#include "config/input_error.h"
#include "model/simulation.h"

namespace exoguard::cli {

namespace {

struct Stats {
    double median, min, max;
};

Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v.front(), v.back()};
}

// Steps per second of standing under PD hold with ankle balance (no recording, no fall checks
// beyond the rollout's own), for one model variant.
std::vector<double> benchVariant(model::ExoVariant variant, double seconds, int runs,
                                 const model::IntegratorConfig& integrator = {},
                                 model::HumanProfile profile = model::HumanProfile::Paper) {
    model::ModelConfig cfg;
    cfg.human.profile = profile;
    cfg.exo.variant = variant;
    cfg.integrator = integrator;
    model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), cfg);
    const SimTK::State s0 = sys.makeDefaultState();
    std::array<double, controllers::kNumActuated> pose;
    sys.getCoordinateValues(s0, pose.data());
    std::vector<double> rates;
    for (int r = 0; r < runs; ++r) {
        controllers::PdHoldController ctrl(controllers::defaultPdGains(), pose, controllers::defaultBalanceGains(profile));
        model::Simulation sim(sys);
        sim.initialize(s0);
        controllers::RolloutOptions opt;
        opt.duration = seconds;
        opt.record = false;
        const auto res = controllers::runRollout(sim, ctrl, nullptr, opt);
        rates.push_back(sim.getStepCount() / res.wall_seconds);
    }
    return rates;
}

// Control steps per second of the walking environment with observation, reward and policy-sized
// work included (zero actions: the cost does not depend on them).
std::vector<double> benchWalkEnv(double seconds, int runs, const model::IntegratorConfig& integrator = {}) {
    learning::WalkTaskConfig cfg;
    cfg.human_profile = model::HumanProfile::Paper;  // the rates every earlier bench reported
    cfg.episode_seconds = seconds;
    cfg.integrator = integrator.kind;
    cfg.substep = integrator.substep;
    learning::WalkEnv env(cfg);
    std::vector<double> rates;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env.getActionSize());
    for (int r = 0; r < runs; ++r) {
        env.reset(1234 + r);
        long long steps = 0;
        const auto t0 = std::chrono::steady_clock::now();
        while (true) {
            const auto res = env.step(zero);
            steps += cfg.policy_interval_steps;
            if (res.end != learning::StepEnd::kContinue) {
                if (steps * 0.002 >= seconds) break;
                env.reset(99 + steps);
            }
            if (steps * 0.002 >= seconds) break;
        }
        rates.push_back(steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return rates;
}

}  // namespace

Runner addBenchCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("bench", "Measure simulation speed (single thread)");
    auto json = std::make_shared<bool>(false);
    auto seconds = std::make_shared<double>(2.0);
    auto runs = std::make_shared<int>(3);
    cmd->add_flag("--json", *json, "Machine-readable output on stdout");
    cmd->add_option("--seconds", *seconds, "Simulated seconds per run")->capture_default_str();
    cmd->add_option("--runs", *runs, "Runs per measurement (median, min, max)")->capture_default_str();
    return [json, seconds, runs]() {
        if (*runs < 1 || *runs > 100) throw InputError(fmt::format("--runs = {}: expected 1..100", *runs));
        if (!(*seconds > 0 && *seconds <= 600)) throw InputError(fmt::format("--seconds = {}: expected (0, 600]", *seconds));
        nlohmann::json j;
        j["runs"] = *runs;
        j["sim_seconds_per_run"] = *seconds;
        j["control_interval_s"] = 0.002;
        j["task"] = "standing, PD hold + ankle balance, SemiExplicitEuler 4 x 0.5 ms per 2 ms step, the paper profile";
        const std::pair<const char*, model::ExoVariant> variants[] = {
            {"human", model::ExoVariant::None},
            {"human_sagittal", model::ExoVariant::Sagittal},
            {"human_sagittal_frontal", model::ExoVariant::SagittalFrontal}};
        for (const auto& [key, v] : variants) {
            const Stats st = stats(benchVariant(v, *seconds, *runs));
            j[std::string(key) + "_steps_per_s"] = st.median;
            j[std::string(key) + "_steps_per_s_min"] = st.min;
            j[std::string(key) + "_steps_per_s_max"] = st.max;
            j[std::string(key) + "_realtime_factor"] = st.median * 0.002;
            if (!*json)
                fmt::print("{:<24} {:>8.0f} steps/s (min {:.0f}, max {:.0f}), {:.1f}x real time\n", key, st.median,
                           st.min, st.max, st.median * 0.002);
        }
        {
            const Stats st = stats(benchWalkEnv(*seconds, *runs));
            j["walk_env_control_steps_per_s"] = st.median;
            j["walk_env_control_steps_per_s_min"] = st.min;
            j["walk_env_control_steps_per_s_max"] = st.max;
            if (!*json) fmt::print("{:<24} {:>8.0f} control steps/s (min {:.0f}, max {:.0f})\n", "walk_env", st.median, st.min, st.max);
        }
        {   // The fast path (bench/README.md, "Implicit damping"): a different simulation, which no
            // shipped policy was trained on; its rates against the default's, in the same run.
            model::IntegratorConfig fast;
            fast.kind = model::IntegratorKind::ImplicitDampingEuler;
            fast.substep = 0.002;
            const Stats stand = stats(benchVariant(model::ExoVariant::Sagittal, *seconds, *runs, fast));
            const Stats walk = stats(benchWalkEnv(*seconds, *runs, fast));
            j["fast_path"] = "ImplicitDampingEuler, one 2 ms step per control step";
            j["human_sagittal_fast_path_steps_per_s"] = stand.median;
            j["human_sagittal_fast_path_steps_per_s_min"] = stand.min;
            j["human_sagittal_fast_path_steps_per_s_max"] = stand.max;
            j["walk_env_fast_path_control_steps_per_s"] = walk.median;
            j["walk_env_fast_path_control_steps_per_s_min"] = walk.min;
            j["walk_env_fast_path_control_steps_per_s_max"] = walk.max;
            j["fast_path_speedup_human_sagittal"] = stand.median / j["human_sagittal_steps_per_s"].get<double>();
            j["fast_path_speedup_walk_env"] = walk.median / j["walk_env_control_steps_per_s"].get<double>();
            if (!*json) {
                fmt::print("{:<24} {:>8.0f} steps/s (min {:.0f}, max {:.0f}), {:.2f}x the default\n", "human_sagittal_fast_path",
                           stand.median, stand.min, stand.max, j["fast_path_speedup_human_sagittal"].get<double>());
                fmt::print("{:<24} {:>8.0f} control steps/s (min {:.0f}, max {:.0f}), {:.2f}x the default\n", "walk_env_fast_path",
                           walk.median, walk.min, walk.max, j["fast_path_speedup_walk_env"].get<double>());
            }
        }
        {   // The human profiles (model/README.md): the human with the sagittal exo standing, each
            // profile on both fixed-step integrators, runs interleaved so that the ratios to paper
            // are measured under the same load.
            model::IntegratorConfig fast;
            fast.kind = model::IntegratorKind::ImplicitDampingEuler;
            fast.substep = 0.002;
            const std::pair<const char*, model::IntegratorConfig> integrators[] = {{"semi_explicit_euler", {}},
                                                                                  {"fast_path", fast}};
            const model::HumanProfile profiles[] = {model::HumanProfile::Paper, model::HumanProfile::Young,
                                                    model::HumanProfile::Older};
            nlohmann::json jp;
            for (const auto& [ikey, ic] : integrators) {
                std::map<model::HumanProfile, std::vector<double>> rates;
                for (int r = 0; r < *runs; ++r)
                    for (model::HumanProfile p : profiles) {
                        const auto one = benchVariant(model::ExoVariant::Sagittal, *seconds, 1, ic, p);
                        rates[p].push_back(one.front());
                    }
                const double paper = stats(rates[model::HumanProfile::Paper]).median;
                for (model::HumanProfile p : profiles) {
                    const Stats st = stats(rates[p]);
                    const std::string key = fmt::format("human_sagittal_{}_{}", model::toString(p), ikey);
                    jp[key + "_steps_per_s"] = st.median;
                    jp[key + "_cost_vs_paper"] = paper / st.median;
                    if (!*json)
                        fmt::print("{:<44} {:>8.0f} steps/s (min {:.0f}, max {:.0f}), {:.2f}x the paper profile's cost\n",
                                   key, st.median, st.min, st.max, paper / st.median);
                }
            }
            j["human_profiles"] = jp;
        }
        for (const learning::BenchResult& b : {learning::benchMlpInference(), learning::benchPpoUpdate()}) {
            j[b.name] = b.value;
            if (!*json) fmt::print("{:<24} {:>8.3g} {} ({})\n", b.name, b.value, b.unit, b.description);
        }
        {  // the fall predictor (issue 7): the shipped imu+encoder one, else a synthetic one
            const learning::SvmPredictBench b = learning::benchSvmPredict(dataPath("trained/predictor-imu+encoder"));
            j["svm_predict_us"] = b.microseconds;
            j["svm_predict_support_vectors"] = b.support_vectors;
            j["svm_predict_model"] = b.model;
            if (!*json) fmt::print("{:<24} {:>8.3g} us ({} support vectors, {})\n", "svm_predict_us", b.microseconds, b.support_vectors, b.model);
        }
        j["sagittal_cost_ratio"] = j["human_steps_per_s"].get<double>() / j["human_sagittal_steps_per_s"].get<double>();
        if (*json) std::cout << j.dump(2) << "\n";
        return 0;
    };
}

}  // namespace exoguard::cli
