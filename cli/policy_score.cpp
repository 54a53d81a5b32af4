#include "cli/policy_score.h"

#include <chrono>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "cli/artifact_dir.h"
#include "cli/self_process.h"
#include "cli/source_commit.h"
#include "config/input_error.h"

namespace exoguard::cli {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

namespace {

// The value of each key, or null where it is missing.
ordered_json pick(const ordered_json& j, std::initializer_list<const char*> keys) {
    ordered_json out = ordered_json::object();
    for (const char* k : keys) out[k] = j.contains(k) ? j[k] : ordered_json(nullptr);
    return out;
}

ordered_json validateScores(const ordered_json& val, const fs::path& file) {
    try {
        const double n = val.at("num_trials").get<double>();
        const ordered_json& checks = val.at("checks");
        double passed = 0;
        ordered_json failing = ordered_json::array();
        for (const auto& c : checks) {
            const int p = c.at("trials_passed").get<int>();
            passed += p;
            if (p < n) failing.push_back(c.at("name"));
        }
        ordered_json v;
        v["checks"] = checks.size();
        v["checks_passed_per_trial"] = passed / n;
        v["failing_in_some_trial"] = failing;
        return v;
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(fmt::format("{}: not the trials summary validate --trials writes: {}", file.string(),
                                             e.what()));
    }
}

}  // namespace

ordered_json scoreWalkingPolicy(const fs::path& dir) {
    requireFile(dir / "policy.exgp", "policy score", "a walking policy directory: policy.exgp, train_config.toml");
    TempDir work(dir, "score", "policy score");
    const fs::path& w = work.path();
    const std::string d = dir.string();
    const auto t0 = std::chrono::steady_clock::now();
    // The walker issue's protocol: 8 start phases of the gait suites, and the push tolerance by
    // velocity change (impulse / mass of person and device), 40 ms pushes at random phases: the
    // curve over +-90 deg up to 1.6 m/s, and forward pushes of 1.2-1.6 m/s.
    const int trials = 8;
    const std::string validateName = fmt::format("validate_trials{}", trials);
    runSelfStep({"simulate", "--policy", d, "--duration", "60", "--json"}, w / "simulate_60s.json");
    runSelfStep({"evaluate", "walk", "--policy", d, "--pushes", "200", "--seed", "1", "--json", "--quiet"},
                w / "evaluate_walk_200_seed1.json");
    runSelfStep({"evaluate", "walk", "--policy", d, "--pushes", "320", "--seed", "1", "--push-dv-min", "0",
                 "--push-dv-max", "1.6", "--direction-max", "90", "--push-duration", "0.04", "--json", "--quiet"},
                w / "evaluate_walk_dv_320_seed1.json");
    runSelfStep({"evaluate", "walk", "--policy", d, "--pushes", "100", "--seed", "2", "--push-dv-min", "1.2",
                 "--push-dv-max", "1.6", "--direction-max", "0", "--push-duration", "0.04", "--json", "--quiet"},
                w / "evaluate_walk_dv_forward_100_seed2.json");
    // validate exits 1 when a check fails, which is a score, not a failure of the scoring.
    const std::vector<std::string> validate = {
        "validate", "--policy", d, "--trials", std::to_string(trials), "--suite", "gait_cycle", "--suite", "joint_angles",
        "--suite", "hip_loop", "--suite", "foot_placement", "--no-figures", "--quiet", "--out", (w / validateName).string()};
    const int rc = runSelf(validate, w / (validateName + ".log"), true);
    if (rc > 1) {
        std::ifstream log(w / (validateName + ".log"));
        std::cout << log.rdbuf();
        throw StepFailed(fmt::format("`exoguard validate --policy {} --trials {} ...` exited {} (expected 0 or 1); its "
                                     "log is above",
                                     d, trials, rc),
                         rc >= 128 ? rc : 1);  // a stopped run keeps the signal's code
    }
    const std::string summaryName = validateName + "_summary.json";
    fs::copy_file(w / validateName / "trials_summary.json", w / summaryName);
    const fs::path metaPath = dir / "metadata.json";
    ordered_json meta = fs::exists(metaPath) ? readJsonFile(metaPath) : ordered_json::object();
    const ordered_json sim = readJsonFile(w / "simulate_60s.json");
    const ordered_json push = readJsonFile(w / "evaluate_walk_200_seed1.json");
    const ordered_json dv = readJsonFile(w / "evaluate_walk_dv_320_seed1.json");
    const ordered_json forward = readJsonFile(w / "evaluate_walk_dv_forward_100_seed2.json");
    const ordered_json val = readJsonFile(w / summaryName);
    ordered_json scores;
    scores["simulate_60s"] = pick(sim, {"exo", "fell", "fall_time_s", "gait"});
    scores["evaluate_walk_200_seed1"] = pick(push, {"survival_rate", "survival_rate_by_magnitude"});
    // Survival of the pushes up to 0.4 m/s, summed over the curve's 0.1 m/s bins.
    int upTo04 = 0, survivedUpTo04 = 0;
    for (const auto& bin : dv.at("survival_curve_by_dv")) {
        const std::string range = bin.at("dv_mps").get<std::string>();
        if (std::stod(range.substr(range.find('-') + 1)) <= 0.4 + 1e-9) {
            upTo04 += bin.at("pushes").get<int>();
            survivedUpTo04 += bin.at("survived").get<int>();
        }
    }
    scores["push_tolerance_by_dv"] = {
        {"protocol", "40 ms pushes at random phases, dv = impulse / (person + device mass), 0.1 m/s bins"},
        {"curve_within_90_deg_seed1", dv.at("survival_curve_by_dv")},
        {"survival_up_to_0p4_mps", {{"pushes", upTo04}, {"survived", survivedUpTo04},
                                    {"rate", upTo04 ? double(survivedUpTo04) / upTo04 : 0.0}}},
        {"forward_1p2_to_1p6_mps_seed2", pick(forward, {"pushes", "survival_rate", "survival_curve_by_dv"})}};
    scores[validateName] = validateScores(val, w / summaryName);
    meta["scores"] = scores;
    meta["score_commands"] = {
        "exoguard simulate --policy DIR --duration 60 --json",
        "exoguard evaluate walk --policy DIR --pushes 200 --seed 1 --json",
        "exoguard evaluate walk --policy DIR --pushes 320 --seed 1 --push-dv-min 0 --push-dv-max 1.6 --direction-max 90 "
        "--push-duration 0.04 --json",
        "exoguard evaluate walk --policy DIR --pushes 100 --seed 2 --push-dv-min 1.2 --push-dv-max 1.6 --direction-max 0 "
        "--push-duration 0.04 --json",
        fmt::format("exoguard validate --policy DIR --trials {} --suite gait_cycle --suite joint_angles --suite hip_loop "
                    "--suite foot_placement --no-figures",
                    trials),
    };
    meta["scoring_wall_time_s"] = static_cast<long long>(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    meta["scored_at_commit"] = sourceCommit();
    writeJsonFile(metaPath, meta);
    for (const std::string& f : {std::string("simulate_60s.json"), std::string("evaluate_walk_200_seed1.json"),
                                 std::string("evaluate_walk_dv_320_seed1.json"),
                                 std::string("evaluate_walk_dv_forward_100_seed2.json"), summaryName})
        fs::rename(w / f, dir / f);
    return scores;
}

}  // namespace exoguard::cli
