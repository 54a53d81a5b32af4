// `exoguard policy score DIR`: a walking policy measured against the walker checks (the walker issue's protocol) with the commands
// a user runs, written into DIR.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace exoguard::cli {

/// Runs, as child processes of this binary (cli/self_process.h says why),
///   exoguard simulate --policy DIR --duration 60 --json
///   exoguard evaluate walk --policy DIR --pushes 200 --seed 1 --json
///   exoguard evaluate walk --policy DIR --pushes 320 --seed 1 --push-dv-min 0 --push-dv-max 1.6
///                          --direction-max 90 --push-duration 0.04 --json     (push tolerance by dv)
///   exoguard evaluate walk --policy DIR --pushes 100 --seed 2 --push-dv-min 1.2 --push-dv-max 1.6
///                          --direction-max 0 --push-duration 0.04 --json      (forward, 1.2-1.6 m/s)
///   exoguard validate --policy DIR --trials 8 --suite gait_cycle --suite joint_angles --suite hip_loop
///                     --suite foot_placement --no-figures
/// in a temporary directory DIR/.score.XXXXXX, then writes "scores", "score_commands",
/// "scoring_wall_time_s" and "scored_at_commit" into DIR/metadata.json (its other keys are kept;
/// created if missing) and moves the runs' JSON (simulate_60s.json, evaluate_walk_*.json,
/// validate_trials8_summary.json) into DIR. Nothing of it is in DIR until all have run.
/// @return the "scores" written.
/// @throws InputError if DIR/policy.exgp is missing; StepFailed if a step fails (validate: exit
/// above 1, its log printed on stdout).
nlohmann::ordered_json scoreWalkingPolicy(const std::filesystem::path& dir);

}  // namespace exoguard::cli
