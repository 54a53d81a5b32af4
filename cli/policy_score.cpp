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
    runSelfStep({"simulate", "--policy", d, "--duration", "60", "--json"}, w / "simulate_60s.json");
    runSelfStep({"evaluate", "walk", "--policy", d, "--pushes", "200", "--seed", "1", "--json"},
                w / "evaluate_walk_200_seed1.json");
    // validate exits 1 when a check fails, which is a score, not a failure of the scoring.
    const std::vector<std::string> validate = {
        "validate", "--policy", d, "--trials", "4", "--suite", "gait_cycle", "--suite", "joint_angles", "--suite",
        "hip_loop", "--suite", "foot_placement", "--no-figures", "--out", (w / "validate_trials4").string()};
    const int rc = runSelf(validate, w / "validate_trials4.log", true);
    if (rc > 1) {
        std::ifstream log(w / "validate_trials4.log");
        std::cout << log.rdbuf();
        throw StepFailed(fmt::format("`exoguard validate --policy {} --trials 4 ...` exited {} (expected 0 or 1); its "
                                     "log is above",
                                     d, rc),
                         rc >= 128 ? rc : 1);  // a stopped run keeps the signal's code
    }
    fs::copy_file(w / "validate_trials4" / "trials_summary.json", w / "validate_trials4_summary.json");
    const fs::path metaPath = dir / "metadata.json";
    ordered_json meta = fs::exists(metaPath) ? readJsonFile(metaPath) : ordered_json::object();
    const ordered_json sim = readJsonFile(w / "simulate_60s.json");
    const ordered_json push = readJsonFile(w / "evaluate_walk_200_seed1.json");
    const ordered_json val = readJsonFile(w / "validate_trials4_summary.json");
    ordered_json scores;
    scores["simulate_60s"] = pick(sim, {"exo", "fell", "fall_time_s", "gait"});
    scores["evaluate_walk_200_seed1"] = pick(push, {"survival_rate", "survival_rate_by_magnitude"});
    scores["validate_trials4"] = validateScores(val, w / "validate_trials4_summary.json");
    meta["scores"] = scores;
    meta["score_commands"] = {
        "exoguard simulate --policy DIR --duration 60 --json",
        "exoguard evaluate walk --policy DIR --pushes 200 --seed 1 --json",
        "exoguard validate --policy DIR --trials 4 --suite gait_cycle --suite joint_angles --suite hip_loop --suite "
        "foot_placement --no-figures",
    };
    meta["scoring_wall_time_s"] = static_cast<long long>(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    meta["scored_at_commit"] = sourceCommit();
    writeJsonFile(metaPath, meta);
    for (const char* f : {"simulate_60s.json", "evaluate_walk_200_seed1.json", "validate_trials4_summary.json"})
        fs::rename(w / f, dir / f);
    return scores;
}

}  // namespace exoguard::cli
