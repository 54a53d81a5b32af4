// exoguard train walk: PPO training of the human walking policy (run under mpirun for more ranks).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/human_profile_flag.h"
#include "cli/source_commit.h"
#include "rl/mpi_context.h"
#include "rl/ppo_config.h"
#include "rl/ppo_trainer.h"
#include "tasks/walk/walk_task.h"
#include "config/data_paths.h"
#include "config/input_error.h"
#include "model/model_config.h"

namespace exoguard::cli {

namespace {

struct TrainFlags {
    std::string config = dataPath("configs/walk.toml");
    std::string out;
    bool resume = false;
    std::string commandLine;
    HumanProfileFlag profile;
};

}  // namespace

Runner addTrainCommand(CLI::App& app, const std::string& commandLine) {
    auto* cmd = app.add_subcommand("train", "Train a policy with PPO (mpirun -np N exoguard train ... for N ranks)");
    cmd->require_subcommand(1);
    auto* walk = cmd->add_subcommand("walk", "The human walking policy (DeepMimic-style imitation under pushes)");
    auto f = std::make_shared<TrainFlags>();
    f->commandLine = commandLine;
    walk->add_option("--config", f->config, "TOML config: [training] [ppo] [optimizer] [network] [normalizer] [env]")
        ->capture_default_str();
    walk->add_option("--out", f->out, "Output directory (checkpoint, log, learning curve, policy)")->required();
    walk->add_flag("--resume", f->resume, "Continue from DIR's checkpoint");
    f->profile.add(*walk);
    const Runner recovery = withTrainPredictorCommand(*cmd, commandLine, addTrainRecoveryCommand(*cmd, commandLine));
    return [f, walk, recovery]() {
        if (!walk->parsed()) return recovery();
        learning::requireTrainingConfigTables(f->config, {"env"});
        learning::PpoConfig ppo = learning::loadPpoConfig(f->config, {"env", "curriculum"});  // InputError on bad input
        learning::WalkTaskConfig env = learning::loadWalkTaskConfig(f->config);
        if (auto p = f->profile.get()) env.human_profile = *p;
        const auto t0 = std::chrono::steady_clock::now();
        learning::TrainerOptions opt;
        opt.outputDir = f->out;
        opt.start = f->resume ? learning::StartMode::kResume : learning::StartMode::kFresh;
        opt.title = "exoguard train walk";
        opt.mirrorObservation = learning::mirrorWalkObservation;
        opt.mirrorAction = learning::mirrorWalkAction;
        const learning::WalkCurriculumConfig curriculum = learning::loadWalkCurriculumConfig(f->config);
        auto level = std::make_shared<learning::WalkCurriculumLevel>();
        if (curriculum.enabled) *level = {curriculum.initial_assist, curriculum.initial_push_scale};
        const learning::CurriculumHistory history(std::filesystem::path(f->out) / "curriculum.csv");
        const double stepSeconds = env.policy_interval_steps * model::ModelConfig{}.integrator.control_interval;
        const auto& mpi = learning::MpiContext::get();
        if (curriculum.enabled) {
            // Every rank's envs read the level; rank 0 decides it from the complete log row.
            opt.onIterationEnd = [&, level](const learning::IterationLog& row) {
                std::vector<double> v{level->assist, level->push_scale};
                if (mpi.isRoot()) {
                    const learning::WalkCurriculumLevel next =
                        learning::advanceCurriculum(curriculum, *level, row, env.episode_seconds, stepSeconds);
                    v = {next.assist, next.push_scale};
                    history.append(row.iteration, next);
                }
                mpi.broadcastFromRoot(v);
                *level = {v[0], v[1]};
            };
        }
        learning::PpoTrainer trainer(
            [env, curriculum, level](int) { return std::make_unique<learning::WalkEnv>(env, curriculum, level); }, ppo,
            opt);
        if (curriculum.enabled) {
            std::vector<double> v{level->assist, level->push_scale};
            if (mpi.isRoot()) {
                const learning::WalkCurriculumLevel at = history.levelAt(trainer.getIteration(), *level);
                v = {at.assist, at.push_scale};
            }
            mpi.broadcastFromRoot(v);
            *level = {v[0], v[1]};
            if (mpi.isRoot())
                fmt::print("curriculum at iteration {}: assist {:.3f}, push scale {:.3f} ({})\n", trainer.getIteration(),
                           level->assist, level->push_scale, (std::filesystem::path(f->out) / "curriculum.csv").string());
        }
        if (learning::MpiContext::get().getRank() == 0) {
            // The whole config, [env] included, travels with the policy (simulate --policy reads it).
            std::filesystem::create_directories(f->out);
            std::filesystem::copy_file(f->config, f->out + "/train_config.toml",
                                       std::filesystem::copy_options::overwrite_existing);
        }
        const learning::TrainingSummary summary = trainer.run();
        if (learning::MpiContext::get().getRank() == 0) {
            nlohmann::json meta;
            meta["command"] = f->commandLine;
            meta["config_file"] = f->config;
            meta["seed"] = ppo.seed;
            meta["commit"] = sourceCommit();
            meta["ranks"] = learning::MpiContext::get().getSize();
            meta["samples"] = summary.samples;
            meta["iterations"] = summary.iterations;
            meta["last_mean_return"] = summary.lastMeanReturn;
            if (curriculum.enabled) meta["curriculum_level"] = {{"assist", level->assist}, {"push_scale", level->push_scale}};
            meta["session_wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const std::string path = f->out + "/metadata.json";
            std::ofstream(path + ".tmp") << meta.dump(2) << "\n";
            std::filesystem::rename(path + ".tmp", path);
            fmt::print("trained {} samples in {} iterations; mean return {:.3f}; {}\n", summary.samples,
                       summary.iterations, summary.lastMeanReturn, path);
        }
        return 0;
    };
}

}  // namespace exoguard::cli
