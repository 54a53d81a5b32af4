// exoguard stability: the stability region of the walker (largest push survived per direction),
// with or without a recovery device; directions spread over MPI ranks under mpirun.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "learning/mpi_context.h"
#include "learning/recovery_device.h"
#include "model/data_paths.h"
#include "model/input_error.h"
#include "validation/stability_experiment.h"

namespace exoguard::cli {

namespace {
struct StabilityFlags {
    std::string policy = dataPath("trained/walk");
    std::string device = "none";
    std::string phase_of = "left-swing";
    validation::RegionExperimentOptions region;
    std::string out;
    bool json = false;
};
}  // namespace

Runner addStabilityCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("stability", "Stability region: the largest push survived in each direction");
    auto f = std::make_shared<StabilityFlags>();
    auto& r = f->region;
    r.threads = 2;
    cmd->add_option("--policy", f->policy, "Walking policy directory")->capture_default_str();
    cmd->add_option("--device", f->device, "Recovery device directory (exoguard train recovery --out), or none")
        ->capture_default_str();
    cmd->add_option("--phase", r.phase_pct, "Push onset, % of the interval --phase-of names")->capture_default_str();
    cmd->add_option("--phase-of", f->phase_of,
                    "left-swing (left toe-off to heel strike, from the walk's ground forces), left-cycle (left heel "
                    "strike to the next) or clip (the reference clip's cycle)")
        ->capture_default_str();
    cmd->add_option("--directions", r.directions, "Number of directions over 360 deg")->capture_default_str();
    cmd->add_option("--resolution", r.resolution_N, "Magnitude resolution [N]")->capture_default_str();
    cmd->add_option("--max", r.max_magnitude_N, "Largest magnitude tried [N]")->capture_default_str();
    cmd->add_option("--ladder-step", r.ladder_step_N,
                    "Pushes go up in steps of this [N] to the first fall, then bisection to --resolution; 0: bisection "
                    "on [0, --max] (assumes survival is monotone in magnitude)")
        ->capture_default_str();
    cmd->add_option("--duration", r.push_duration, "Push duration [s]")->capture_default_str();
    cmd->add_option("--threads", r.threads, "Simulations in parallel on each rank")->capture_default_str();
    cmd->add_option("--warmup", r.warmup, "Walking before the interval of the push may start [s]")->capture_default_str();
    cmd->add_option("--settle", r.settle, "Walking after the push that counts as survived [s]")->capture_default_str();
    cmd->add_option("--out", f->out, "Write region.csv, region.json and the polar figure here");
    cmd->add_flag("--json", f->json, "area_N2, max_survived_N_by_direction, cost and timing on stdout");
    return [f]() {
        validation::RegionExperimentOptions o = f->region;
        o.timing = validation::parsePushTiming(f->phase_of, "--phase-of");
        o.use_mpi = true;  // only when launched with several ranks
        auto walker = std::make_shared<const validation::WalkerPolicy>(validation::loadWalkerPolicy(f->policy));
        std::shared_ptr<const learning::RecoveryDevice> device;
        if (f->device != "none")
            device = std::make_shared<const learning::RecoveryDevice>(learning::loadRecoveryDevice(f->device));
        const validation::WalkingScene scene(walker, device);
        const validation::RegionExperimentResult res = validation::computeSceneStabilityRegion(scene, o);
        const bool root = !validation::isLaunchedWithSeveralRanks() || learning::MpiContext::get().isRoot();
        if (!root) return 0;
        nlohmann::ordered_json j = res.toJson();
        j["policy"] = f->policy;
        j["device"] = f->device;
        j["phase_pct"] = o.phase_pct;
        j["phase_of"] = f->phase_of;
        j["push_duration_s"] = o.push_duration;
        j["settle_s"] = o.settle;
        if (!f->out.empty()) {
            std::filesystem::create_directories(f->out);
            validation::writeRegionCsv(std::filesystem::path(f->out) / "region.csv", res.region);
            std::ofstream(std::filesystem::path(f->out) / "region.json") << j.dump(2) << "\n";
            const std::string name = device ? "with device " + f->device : std::string("walking policy, no device");
            const std::string err = validation::writeStabilityRegionFigure({{name, res.region}}, f->out, "stability_region",
                                                                           "Stability region");
            if (!err.empty()) std::cerr << "figure: " << err << "\n";
        }
        if (f->json) std::cout << j.dump(2) << "\n";
        else fmt::print("area {:.0f} N^2 from {} simulations ({} on an exhaustive grid, {:.1f} %) in {:.1f} s on {} "
                        "rank(s) x {} thread(s); push at {:.3f} s\n",
                        res.region.area_N2, res.region.evaluations, res.exhaustive_grid_evaluations,
                        100.0 * res.region.evaluations / static_cast<double>(res.exhaustive_grid_evaluations),
                        res.wall_seconds, res.ranks, res.threads, res.onset.time);
        return 0;
    };
}

}  // namespace exoguard::cli
