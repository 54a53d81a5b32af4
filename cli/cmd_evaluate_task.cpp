// exoguard evaluate task: the walking policy on its own training task, at a chosen assistant level.
#include <array>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/human_profile_flag.h"
#include "cli/flag_checks.h"
#include "cli/policy_setup.h"
#include "tasks/walk/walk_curriculum.h"
#include "tasks/walk/walk_task.h"
#include "config/input_error.h"

namespace exoguard::cli {

namespace {
struct EvaluateTaskFlags {
    std::string policy;
    double assist = 0.0, push_scale = 0.0;
    int episodes = 10;
    unsigned long long seed = 1000;
    bool json = false;
    HumanProfileFlag profile;
};
}  // namespace

Runner withEvaluateTaskCommand(CLI::App& evaluate, Runner other) {
    auto* sub = evaluate.add_subcommand(
        "task", "The walking policy's mean action on its training task: episode lengths and reward terms, at an "
                "assistant level");
    auto f = std::make_shared<EvaluateTaskFlags>();
    sub->add_option("--policy", f->policy, "Policy or training-run directory (policy.exgp, train_config.toml)")
        ->required();
    sub->add_option("--assist", f->assist, "Level of the training curriculum's pelvis assistant, 0..1 (its gains "
                                           "from the run's [curriculum])")
        ->capture_default_str();
    sub->add_option("--push-scale", f->push_scale, "Pushes of [env], scaled by this, 0..1")->capture_default_str();
    sub->add_option("--episodes", f->episodes, "Episodes; episode e starts from seed + e")->capture_default_str();
    sub->add_option("--seed", f->seed, "Seed of the first episode (start phase and pushes)")
        ->check(nonNegativeInteger())
        ->capture_default_str();
    sub->add_flag("--json", f->json, "Machine-readable output on stdout");
    f->profile.add(*sub);
    Runner mine = [f]() {
        if (f->episodes < 1 || f->episodes > 100000)
            throw InputError(fmt::format("--episodes = {}: expected 1..100000", f->episodes));
        const learning::WalkerPolicy walker = learning::loadWalkerPolicy(f->policy, f->profile.get());
        const std::unique_ptr<learning::WalkEnv> envAtLevel = learning::makeWalkEnvAtLevel(
            walker.task, f->policy + "/train_config.toml", f->assist, f->push_scale, "--assist", "--push-scale");
        learning::WalkEnv& env = *envAtLevel;
        const double stepSeconds =
            walker.task.policy_interval_steps * env.getSystem().getConfig().integrator.control_interval;
        std::vector<double> seconds;
        learning::WalkRewardTerms sum;
        std::array<double, learning::kWalkActionSize> poseErrorSq{};
        long steps = 0;
        int truncated = 0;
        double asymmetrySq = 0;  // Σ ‖μ(o) − M_a μ(M_o o)‖² over the control steps
        const int actionSize = learning::walkActionSize(walker.task);
        Eigen::VectorXf obs(learning::kWalkObservationSize), act(actionSize);
        Eigen::VectorXf obsMirrored(learning::kWalkObservationSize), actMirrored(actionSize);
        for (int e = 0; e < f->episodes; ++e) {
            Eigen::VectorXd o = env.reset(f->seed + e);
            learning::StepResult r;
            int n = 0;
            do {
                obs = o.cast<float>();
                walker.policy.calcAction(obs.data(), act.data());
                obsMirrored = learning::mirrorWalkObservation(o).cast<float>();
                walker.policy.calcAction(obsMirrored.data(), actMirrored.data());
                asymmetrySq += (act.cast<double>() - learning::mirrorWalkAction(actMirrored.cast<double>())).head(learning::kWalkActionSize).squaredNorm();
                r = env.step(act.cast<double>());
                const learning::WalkRewardTerms& t = env.getLastRewardTerms();
                sum.pose += t.pose, sum.com += t.com, sum.end_effector += t.end_effector;
                sum.torque_sq += t.torque_sq, sum.total += t.total;
                for (int i = 0; i < learning::kWalkActionSize; ++i) poseErrorSq[i] += t.pose_error[i] * t.pose_error[i];
                o = r.observation;
                ++n;
            } while (r.end == learning::StepEnd::kContinue);
            truncated += r.end == learning::StepEnd::kTruncated;
            seconds.push_back(n * stepSeconds);
            steps += n;
        }
        double mean = 0;
        for (double s : seconds) mean += s / seconds.size();
        nlohmann::json j;
        j["policy"] = f->policy;
        j["human_profile"] = model::toString(walker.task.human_profile);
        j["assist"] = f->assist;
        j["push_scale"] = f->push_scale;
        j["episodes"] = f->episodes;
        j["seed"] = f->seed;
        j["episode_seconds_max"] = walker.task.episode_seconds;
        j["mean_episode_s"] = mean;
        j["episodes_to_the_time_limit"] = truncated;
        j["episode_s"] = seconds;
        j["reward_terms_mean_per_step"] = {{"pose", sum.pose / steps},
                                           {"com", sum.com / steps},
                                           {"end_effector", sum.end_effector / steps},
                                           {"torque_sq", sum.torque_sq / steps},
                                           {"total", sum.total / steps}};
        // Which joints the pose term pays for: RMS of q − q̂ over every control step, in degrees.
        const std::vector<std::string> names = env.getSystem().getHuman().coordinateNames();
        nlohmann::json rms = nlohmann::json::object();
        for (int i = 0; i < learning::kWalkActionSize; ++i)
            rms[names.at(i)] = std::sqrt(poseErrorSq[i] / steps) * 180.0 / M_PI;
        j["pose_error_rms_deg_by_coordinate"] = rms;
        // How far the policy is from its own mirror image on the states it visits: the RMS over
        // steps and the 23 actions of μ(o) − M_a μ(M_o o), the quantity the [ppo]
        // mirror_loss_weight term minimises (learning/ppo_loss.h). 0 for a symmetric policy.
        j["mirror_asymmetry_rms_deg"] = std::sqrt(asymmetrySq / (double(steps) * learning::kWalkActionSize)) * 180.0 / M_PI;
        if (f->json) std::cout << j.dump(2) << "\n";
        else fmt::print("{}\n", j.dump(2));
        return 0;
    };
    return [sub, mine, other]() { return sub->parsed() ? mine() : other(); };
}

}  // namespace exoguard::cli
