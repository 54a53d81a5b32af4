// exoguard: the command-line program. Subcommands live in cmd_*.cpp.
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "cli/commands.h"
#include "config/input_error.h"

int main(int argc, char** argv) {
    CLI::App app{"ExoGuard: a hip exoskeleton that learns to prevent falls (Kumar et al. ICRA 2020, on Simbody)"};
    app.require_subcommand(1);
    std::map<CLI::App*, exoguard::cli::Runner> runners;
    auto add = [&](exoguard::cli::Runner r) { runners[app.get_subcommands({}).back()] = std::move(r); };
    std::string commandLine;
    for (int i = 0; i < argc; ++i) commandLine += (i ? " " : "") + std::string(argv[i]);
    add(exoguard::cli::addModelCommand(app));
    add(exoguard::cli::addSimulateCommand(app, commandLine));
    add(exoguard::cli::addBenchCommand(app));
    add(exoguard::cli::addValidateCommand(app, commandLine));
    add(exoguard::cli::addReferenceCommand(app));
    add(exoguard::cli::addTrainCommand(app, commandLine));
    add(exoguard::cli::addEvaluateCommand(app));
    add(exoguard::cli::addStabilityCommand(app));
    add(exoguard::cli::addDatasetCommand(app, commandLine));
    add(exoguard::cli::addTuneCommand(app));
    add(exoguard::cli::addScaleCommand(app));
    add(exoguard::cli::addAnalyzeCommand(app));
    add(exoguard::cli::addPolicyCommand(app));
    add(exoguard::cli::addPredictorCommand(app));
    add(exoguard::cli::addDeviceCommand(app));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help is a ParseError with exit code 0; everything else is bad input: exit 2.
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        for (auto& [sub, run] : runners)
            if (sub->parsed()) return run();
    } catch (const exoguard::InputError& e) {
        std::cerr << "exoguard: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "exoguard: internal error: " << e.what() << "\n";
        return 3;
    }
    return 2;
}
