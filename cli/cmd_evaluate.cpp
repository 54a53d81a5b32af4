// exoguard evaluate walk: push robustness of a trained walking policy.
#include <iostream>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/model_setup.h"
#include "cli/policy_setup.h"
#include "controllers/rollout.h"
#include "learning/exported_policy.h"
#include "learning/walk_task.h"
#include "model/data_paths.h"
#include "model/input_error.h"
#include "model/reference_motion.h"

namespace exoguard::cli {

namespace {
struct EvaluateFlags {
    std::string policy = dataPath("trained/walk");
    std::string model_file;  ///< empty: the kima port
    int pushes = 200;
    unsigned long long seed = 1;
    double warmup = 2.0, after = 3.0;
    bool json = false;
};
}  // namespace

Runner addEvaluateCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("evaluate", "Evaluate a trained policy");
    cmd->require_subcommand(1);
    auto* walk = cmd->add_subcommand("walk", "Push robustness of the walking policy (training distribution of pushes)");
    auto f = std::make_shared<EvaluateFlags>();
    walk->add_option("--policy", f->policy, "Policy directory (policy.exgp, train_config.toml)")->capture_default_str();
    walk->add_option("--pushes", f->pushes, "Number of pushed trials")->capture_default_str();
    walk->add_option("--seed", f->seed, "Seed of the push draws and start phases")->capture_default_str();
    walk->add_option("--warmup", f->warmup, "Walking before the push window [s]")->capture_default_str();
    walk->add_option("--after", f->after, "Walking after the push to count as survived [s]")->capture_default_str();
    walk->add_option("--model", f->model_file, "Human model description (TOML, e.g. from exoguard scale); default: the kima port");
    walk->add_flag("--json", f->json, "Machine-readable output on stdout");
    return withEvaluatePredictorCommand(*cmd, withEvaluateTaskCommand(*cmd, [f]() {
        if (f->pushes < 1 || f->pushes > 100000) throw InputError(fmt::format("--pushes = {}: expected 1..100000", f->pushes));
        const WalkingPolicy walker = loadWalkingPolicy(f->policy);
        const learning::ExportedPolicy& policy = walker.policy;
        const learning::WalkTaskConfig& task = walker.task;
        model::ModelConfig mc;
        mc.exo.variant = model::parseExoVariant(task.exo, "[env] exo");
        model::HumanExoSystem sys(
            model::loadHumanDescription(humanDescriptionFile(f->model_file)), mc);
        const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
        std::mt19937_64 rng(f->seed);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const double bins[5] = {0, 200, 400, 600, 800.0000001};
        std::array<int, 4> n{}, ok{};
        int survived = 0, fellBefore = 0;
        const SimTK::State s0 = sys.makeDefaultState();
        for (int k = 0; k < f->pushes; ++k) {
            // The training distribution: uniform magnitude and direction, 50 ms, at a random time
            // (a random start phase and a random instant within one gait cycle after the warm-up).
            const double phase = u01(rng) * ref.getPeriod();
            model::Push p;
            p.magnitude = task.push_max * u01(rng);
            p.direction = (2 * u01(rng) - 1) * task.push_direction_max * SimTK::Pi / 180.0;
            p.start = f->warmup + u01(rng) * ref.getPeriod();
            p.duration = task.push_duration;
            SimTK::State s = s0;
            model::applyReferencePose(sys, ref.sample(phase), s);
            learning::WalkPolicyController ctrl(sys, ref, policy, task, phase);
            model::Simulation sim(sys);
            sim.initialize(s);
            controllers::RolloutOptions opt;
            opt.duration = p.start + p.duration + f->after;
            opt.pushes = {p};
            opt.record = false;
            const auto r = controllers::runRollout(sim, ctrl, nullptr, opt);
            const bool fellFirst = r.fell && r.fall_time < p.start;
            const bool alive = !r.fell && !r.diverged;
            int b = 0;
            while (b < 3 && p.magnitude >= bins[b + 1]) ++b;
            ++n[b];
            ok[b] += alive;
            survived += alive;
            fellBefore += fellFirst;
        }
        nlohmann::json j;
        j["policy"] = f->policy;
        j["pushes"] = f->pushes;
        j["seed"] = f->seed;
        j["survival_rate"] = static_cast<double>(survived) / f->pushes;
        j["fell_before_push"] = fellBefore;
        for (int b = 0; b < 4; ++b)
            j["survival_rate_by_magnitude"][fmt::format("{:.0f}-{:.0f}", bins[b], std::floor(bins[b + 1]))] =
                n[b] ? nlohmann::json(static_cast<double>(ok[b]) / n[b]) : nlohmann::json(nullptr);
        if (f->json) std::cout << j.dump(2) << "\n";
        else fmt::print("{}\n", j.dump(2));
        return 0;
    }));
}

}  // namespace exoguard::cli
