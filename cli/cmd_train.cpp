// exoguard train walk: PPO training of the human walking policy (run under mpirun for more ranks).
#include <chrono>
#include <vector>
#include <regex>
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
#include "tasks/walk/walk_schedule.h"
#include "tasks/walk/walk_task.h"
#include "config/data_paths.h"
#include "config/input_error.h"
#include "config/strict_toml.h"
#include "model/model_config.h"

namespace exoguard::cli {

namespace {

// The config as given, with [env] human_profile set to `profile` (the line replaced, or added
// after the [env] header, or an [env] table appended): comments and order stay as written.
void writeRunConfig(const std::string& source, const std::string& target, model::HumanProfile profile) {
    std::ifstream in(source);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    const std::string entry = fmt::format("human_profile = \"{}\"", model::toString(profile));
    const std::regex header(R"(^\s*\[\s*env\s*\]\s*(#.*)?$)"), anyHeader(R"(^\s*\[)"),
        key(R"(^\s*human_profile\s*=)");
    int envAt = -1;
    for (int i = 0; i < static_cast<int>(lines.size()); ++i)
        if (std::regex_search(lines[i], header)) envAt = i;
    if (envAt < 0) {
        lines.push_back("");
        lines.push_back("[env]");
        lines.push_back(entry + "  # the run's person (exoguard train walk)");
    } else {
        bool replaced = false;
        for (int i = envAt + 1; i < static_cast<int>(lines.size()) && !std::regex_search(lines[i], anyHeader); ++i)
            if (std::regex_search(lines[i], key)) {
                lines[i] = entry;
                replaced = true;
                break;
            }
        if (!replaced) lines.insert(lines.begin() + envAt + 1, entry + "  # the run's person (exoguard train walk)");
    }
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    // What was written must read back as the run's person.
    const toml::table check = parseTomlText(text, target);
    if (check["env"]["human_profile"].value_or(std::string()) != model::toString(profile))
        throw std::runtime_error(fmt::format("{}: could not record [env] human_profile = {}", target, model::toString(profile)));
    const std::string tmp = target + ".tmp";
    std::ofstream(tmp) << text;
    std::filesystem::rename(tmp, target);
}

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
        learning::PpoConfig ppo = learning::loadPpoConfig(f->config, {"env", "curriculum", "schedule"});  // InputError on bad input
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
        const auto schedule = std::make_shared<const learning::WalkSchedule>(learning::loadWalkSchedule(f->config));
        const auto clock = std::make_shared<learning::ScheduleClock>();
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
        // Every rank's envs read the schedule at the iteration about to be collected.
        auto curriculumHook = opt.onIterationEnd;
        opt.onIterationEnd = [curriculumHook, clock](const learning::IterationLog& row) {
            if (curriculumHook) curriculumHook(row);
            clock->iteration = row.iteration;  // iterations done: the index of the next
        };
        learning::PpoTrainer trainer(
            [env, curriculum, level, schedule, clock](int) {
                auto e = std::make_unique<learning::WalkEnv>(env, curriculum, level);
                e->setSchedule(schedule, clock);
                return e;
            },
            ppo, opt);
        clock->iteration = trainer.getIteration();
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
            // It names the run's person even when the config leaves it to the default or
            // --human-profile overrides it: a config without one is read as `paper` later.
            writeRunConfig(f->config, f->out + "/train_config.toml", env.human_profile);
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
