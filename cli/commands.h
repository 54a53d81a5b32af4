// The exoguard subcommands. Each registers its flags and returns the process exit code:
// 0 success, 1 a check failed (validate), 2 bad input.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace exoguard::cli {

/// Exit statuses of every command (README.md, "The command line"): 0 done, 1 a validation check
/// failed, 2 bad input, 3 an internal error, 4 the simulation diverged (its time and the
/// integrator's reason are printed; the run's outputs say so).
constexpr int kExitDiverged = 4;

using Runner = std::function<int()>;

Runner addModelCommand(CLI::App& app);
Runner addSimulateCommand(CLI::App& app, const std::string& commandLine);
Runner addBenchCommand(CLI::App& app);
Runner addValidateCommand(CLI::App& app, const std::string& commandLine);
Runner addReferenceCommand(CLI::App& app);
Runner addTrainCommand(CLI::App& app, const std::string& commandLine);
/// `train recovery` under the `train` command (cli/cmd_recovery.cpp).
Runner addTrainRecoveryCommand(CLI::App& train, const std::string& commandLine);
Runner addEvaluateCommand(CLI::App& app);
Runner addStabilityCommand(CLI::App& app);
Runner addDatasetCommand(CLI::App& app, const std::string& commandLine);
/// `dataset pack` beside `dataset falls` (cmd_dataset_pack.cpp).
Runner withDatasetPackCommand(CLI::App& dataset, Runner other);
/// `train predictor` / `evaluate predictor` beside the existing subcommands (cmd_predictor.cpp).
Runner withTrainPredictorCommand(CLI::App& train, const std::string& commandLine, Runner other);
Runner withEvaluatePredictorCommand(CLI::App& evaluate, Runner other);
/// `evaluate task` beside the existing subcommands (cmd_evaluate_task.cpp).
Runner withEvaluateTaskCommand(CLI::App& evaluate, Runner other);
Runner addTuneCommand(CLI::App& app);
Runner addScaleCommand(CLI::App& app);
Runner addAnalyzeCommand(CLI::App& app);
/// The pipeline subcommands (scoring and shipping artifacts): they run this program's own subcommands
/// as child processes (cli/self_process.h) and ship into temporary directories renamed into place.
Runner addPolicyCommand(CLI::App& app);     ///< policy score, policy ship (cmd_policy.cpp)
Runner addPredictorCommand(CLI::App& app);  ///< predictor ship (cmd_predictor_ship.cpp)
Runner addDeviceCommand(CLI::App& app);     ///< device ship (cmd_device_ship.cpp)

}  // namespace exoguard::cli
