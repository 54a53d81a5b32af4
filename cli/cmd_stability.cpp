// exoguard stability: the stability region of the walker (largest push survived per direction),
// with or without a recovery device; directions spread over MPI ranks under mpirun.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/artifact_dir.h"
#include "cli/commands.h"
#include "validation/bootstrap.h"
#include "cli/human_profile_flag.h"
#include "cli/flag_checks.h"
#include "rl/mpi_context.h"
#include "tasks/recovery/recovery_device.h"
#include "config/data_paths.h"
#include "config/input_error.h"
#include "experiments/stability_experiment.h"

namespace exoguard::cli {

namespace {
struct StabilityFlags {
    std::string policy = dataPath("trained/walk");
    std::string device = "none";
    std::string exo;  ///< without a device: the exo worn unpowered ("" = the walker's [env] exo)
    std::string phase_of = "left-swing";
    validation::RegionExperimentOptions region;
    int onsets = 1;
    std::string out;
    bool json = false;
    HumanProfileFlag profile;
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
    cmd->add_option("--exo", f->exo,
                    "Without --device: the exoskeleton worn unpowered (none, sagittal or sagittal+frontal; default: the "
                    "one the walker was trained wearing). To compare with a device, give its actuation: the pair then "
                    "differs in the device's control only");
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
    r.threads = 0;  // not given: defaultThreadsPerRank at run time
    cmd->add_option("--threads", r.threads, "Simulations in parallel on each rank (default: the machine's cores shared "
                                            "among the ranks)");
    cmd->add_option("--warmup", r.warmup, "Walking before the interval of the push may start [s]")->capture_default_str();
    cmd->add_option("--settle", r.settle, "Walking after the push that counts as survived [s]")->capture_default_str();
    cmd->add_option("--repeats", r.repeats,
                    "Pushes per magnitude and direction (odd, 1-9), their onsets spread evenly over +-(--jitter); a "
                    "magnitude survives when most of them do")
        ->capture_default_str();
    cmd->add_option("--jitter", r.jitter_s, "Largest onset shift of the repeats [s], (0, 0.05]")->capture_default_str();
    cmd->add_option("--onsets", f->onsets,
                    "Regions at this many successive intervals of the walk (the first after --warmup), with the "
                    "mean and spread of their areas: one saved state is one sample")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    cmd->add_option("--out", f->out, "Write region.csv (region_onsetK.csv), region.json and the polar figure here");
    f->profile.add(*cmd);
    cmd->add_flag("--json", f->json, "area_N2, max_survived_N_by_direction, cost and timing on stdout");
    return [f]() {
        checkOutputDirectory("--out", f->out);
        validation::RegionExperimentOptions o = f->region;
        if (o.threads == 0)
            o.threads = defaultThreadsPerRank(validation::isLaunchedWithSeveralRanks() ? learning::MpiContext::get().getSize() : 1);
        o.timing = validation::parsePushTiming(f->phase_of, "--phase-of");
        o.use_mpi = true;  // only when launched with several ranks
        validation::checkRegionOptions(o, "--");  // bad input before any loading, naming the flag
        std::optional<model::ExoVariant> unpowered;
        if (!f->exo.empty()) unpowered = model::parseExoVariant(f->exo, "--exo");
        auto walker = std::make_shared<const learning::WalkerPolicy>(learning::loadWalkerPolicy(f->policy, f->profile.get()));
        std::shared_ptr<const learning::RecoveryDevice> device;
        if (f->device != "none")
            device = std::make_shared<const learning::RecoveryDevice>(learning::loadRecoveryDevice(f->device));
        if (unpowered && device && *unpowered != device->config.getExoVariant())
            throw InputError(fmt::format("--exo {} disagrees with --device {}, whose actuation is {}", f->exo, f->device,
                                         device->config.actuation));
        const validation::WalkingScene scene(walker, device, unpowered);
        const std::vector<double> warmups =
            validation::successiveOnsetWarmups(scene, o.timing, o.phase_pct, o.warmup, f->onsets, "--onsets");
        std::vector<validation::RegionExperimentResult> results;
        for (double w : warmups) {
            validation::RegionExperimentOptions ok = o;
            ok.warmup = w;
            results.push_back(validation::computeSceneStabilityRegion(scene, ok));
        }
        const validation::RegionExperimentResult& res = results.front();
        const bool root = !validation::isLaunchedWithSeveralRanks() || learning::MpiContext::get().isRoot();
        if (!root) return 0;
        nlohmann::ordered_json j = res.toJson();
        j["policy"] = f->policy;
        j["human_profile"] = model::toString(walker->task.human_profile);
        j["device"] = f->device;
        j["exo"] = model::toString(scene.getExoVariant());
        j["phase_pct"] = o.phase_pct;
        j["phase_of"] = f->phase_of;
        j["push_duration_s"] = o.push_duration;
        j["settle_s"] = o.settle;
        j["repeats"] = o.repeats;
        if (o.repeats > 1) j["jitter_s"] = o.jitter_s;
        std::vector<double> areas;
        double wall = 0;
        for (const auto& r : results) areas.push_back(r.region.area_N2), wall += r.wall_seconds;
        const validation::SampleSummary sum = validation::summarize(areas);
        if (results.size() > 1) {
            // The top-level fields are the first onset's, as with one; these add the others.
            nlohmann::ordered_json on = nlohmann::ordered_json::array();
            for (std::size_t k = 0; k < results.size(); ++k)
                on.push_back({{"warmup_s", warmups[k]}, {"push_time_s", results[k].onset.time},
                              {"interval_s", {results[k].onset.interval_start, results[k].onset.interval_end}},
                              {"area_N2", results[k].region.area_N2}, {"evaluations", results[k].region.evaluations},
                              {"censored_directions", results[k].region.countCensoredDirections()},
                              {"wall_seconds", results[k].wall_seconds}});
            j["onsets"] = on;
            const validation::BootstrapInterval ci = validation::bootstrapMean(areas);
            j["area_N2_over_onsets"] = {{"count", sum.count}, {"mean", sum.mean}, {"sd", sum.sd}, {"min", sum.min},
                                        {"max", sum.max}, {"mean_ci95", {ci.low, ci.high}},
                                        {"ci", "percentile bootstrap over the onsets, 10000 resamples, seed 1"}};
            j["wall_seconds_all_onsets"] = wall;
        }
        if (!f->out.empty()) {
            // Written into a temporary folder beside --out and moved in when all are whole.
            const std::filesystem::path dest = std::filesystem::absolute(f->out);
            std::filesystem::create_directories(dest.parent_path());
            TempDir tmp(dest.parent_path(), dest.filename().string(), "--out");
            const std::string out = tmp.path().string();
            std::vector<validation::NamedRegion> drawn;
            const std::string name = device ? "with device " + f->device : std::string("walking policy, no device");
            for (std::size_t k = 0; k < results.size(); ++k) {
                const std::string csv = k == 0 ? "region.csv" : fmt::format("region_onset{}.csv", k + 1);
                validation::writeRegionCsv(std::filesystem::path(out) / csv, results[k].region);
                drawn.push_back({results.size() == 1 ? name : fmt::format("{}, push at {:.3f} s", name, results[k].onset.time),
                                 results[k].region});
            }
            std::ofstream(std::filesystem::path(out) / "region.json") << j.dump(2) << "\n";
            const std::string err = validation::writeStabilityRegionFigure(drawn, out, "stability_region", "Stability region");
            if (!err.empty()) std::cerr << "figure: " << err << "\n";
            moveFilesInto(tmp, dest);
        }
        if (f->json) {
            std::cout << j.dump(2) << "\n";
            return 0;
        }
        for (const auto& r : results)
            fmt::print("area {:.0f} N^2 from {} simulations ({} on an exhaustive grid, {:.1f} %) in {:.1f} s on {} "
                       "rank(s) x {} thread(s); push at {:.3f} s\n",
                       r.region.area_N2, r.region.evaluations, r.exhaustive_grid_evaluations,
                       100.0 * r.region.evaluations / static_cast<double>(r.exhaustive_grid_evaluations), r.wall_seconds,
                       r.ranks, r.threads, r.onset.time);
        if (results.size() > 1)
            fmt::print("over {} onsets: area {:.0f} +- {:.0f} N^2 (sd), {:.0f} to {:.0f}; {:.1f} s in all\n", sum.count,
                       sum.mean, sum.sd, sum.min, sum.max, wall);
        return 0;
    };
}

}  // namespace exoguard::cli
