// exoguard train walk: PPO training of the human walking policy (run under mpirun for more ranks).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "learning/mpi_context.h"
#include "learning/ppo_config.h"
#include "learning/ppo_trainer.h"
#include "learning/walk_task.h"
#include "model/data_paths.h"
#include "model/input_error.h"

namespace exoguard::cli {

namespace {

std::string gitCommit() {
    std::string cmd = "git -C '" + dataRoot() + "' rev-parse HEAD 2>/dev/null";
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[128];
        while (fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out.empty() ? "unknown" : out;
}

struct TrainFlags {
    std::string config = dataPath("learning/configs/walk.toml");
    std::string out;
    bool resume = false;
    std::string commandLine;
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
    return [f]() {
        learning::PpoConfig ppo;
        try {
            ppo = learning::loadPpoConfig(f->config, {"env"});
        } catch (const std::runtime_error& e) {
            throw InputError(e.what());
        }
        const learning::WalkTaskConfig env = learning::loadWalkTaskConfig(f->config);
        const auto t0 = std::chrono::steady_clock::now();
        learning::TrainerOptions opt;
        opt.outputDir = f->out;
        opt.start = f->resume ? learning::StartMode::kResume : learning::StartMode::kFresh;
        opt.title = "exoguard train walk";
        learning::PpoTrainer trainer([env](int) { return std::make_unique<learning::WalkEnv>(env); }, ppo, opt);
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
            meta["commit"] = gitCommit();
            meta["ranks"] = learning::MpiContext::get().getSize();
            meta["samples"] = summary.samples;
            meta["iterations"] = summary.iterations;
            meta["last_mean_return"] = summary.lastMeanReturn;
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
