// exoguard dataset falls: labelled states for the fall predictor (issue 7); run under mpirun for
// more ranks. Resumes an existing --out file with the same definition.
#include <optional>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/human_profile_flag.h"
#include "cli/flag_checks.h"
#include "cli/source_commit.h"
#include "cli/policy_setup.h"
#include "tasks/falls/fall_dataset.h"
#include "rl/mpi_context.h"
#include "config/data_paths.h"
#include "config/input_error.h"

namespace exoguard::cli {

std::unique_ptr<learning::FallDatasetWalker> makeFallWalker(const std::string& policy,
                                                            learning::FallPushDistribution* pushes,
                                                            std::optional<model::HumanProfile> profile,
                                                            const std::string& exo) {
    if (policy == "standing") {
        if (pushes) *pushes = learning::pushDistributionOf(learning::WalkTaskConfig{});
        model::ModelConfig mc;
        if (profile) mc.human.profile = *profile;
        if (!exo.empty()) mc.exo.variant = model::parseExoVariant(exo, "--exo");
        return learning::makeStandingWalker(mc);
    }
    learning::WalkerPolicy w = learning::loadWalkerPolicy(policy, profile);
    // The exo worn (unpowered): a device's predictor learns the person dressed as the device will dress
    // them. It is recorded in the file's header ("walker": "exo").
    if (!exo.empty()) w.task.exo = model::toString(model::parseExoVariant(exo, "--exo"));
    if (pushes) *pushes = learning::pushDistributionOf(w.task);
    return learning::makePolicyWalker(w.policy, w.task, policy);
}

std::string defaultFallPolicy() { return shippedWalkingPolicy(); }

namespace {
struct DatasetFlags {
    long long samples = 0;
    unsigned long long seed = 1;
    std::string policy = defaultFallPolicy();
    std::string out;
    double horizon = 1.5, window = 3.0, delay = 0.040;
    int chunk = 4;
    int per_push = 4;
    std::vector<double> onset;
    std::vector<double> push_dv;
    std::optional<double> push_duration;
    bool quiet = false;
    HumanProfileFlag profile;
    std::string exo;
};
}  // namespace

Runner addDatasetCommand(CLI::App& app, const std::string& commandLine) {
    auto* cmd = app.add_subcommand("dataset", "Generate a dataset (mpirun -np N exoguard dataset falls ... for N ranks); pack one into gzip parts");
    cmd->require_subcommand(1);
    auto* falls = cmd->add_subcommand(
        "falls", "Labelled states for the fall predictor: walk, push (the walking policy's training distribution), "
                 "observe the delayed device sensors and the full state, label fell/recovered within the horizon");
    auto f = std::make_shared<DatasetFlags>();
    falls->add_option("--samples", f->samples, "Number of samples in the file")->required();
    falls->add_option("--seed", f->seed, "Dataset seed (sample i uses its own seed from it)")
        ->check(nonNegativeInteger())
        ->capture_default_str();
    falls->add_option("--policy", f->policy,
                      "Walking policy directory, or 'standing' (PD standing controller with ankle balance); default "
                      "trained/walk when it exists")
        ->capture_default_str();
    falls->add_option("--out", f->out, "Dataset file (CSV with a header); an existing file is resumed")->required();
    falls->add_option("--horizon", f->horizon, "Label: a fall within this long after the observed instant [s]")
        ->capture_default_str();
    falls->add_option("--observe-window", f->window, "Observed instant uniform in [onset, onset + window] [s]")
        ->capture_default_str();
    falls->add_option("--observations-per-push", f->per_push,
                      "Observed instants per pushed rollout, each a sample with its own label (they share the walk "
                      "and the push: cross-validation keeps them in one fold); --samples must be a multiple")
        ->capture_default_str();
    falls->add_option("--delay", f->delay, "The device's sensor latency [s]")->capture_default_str();
    falls->add_option("--push-onset", f->onset,
                      "Push onset uniform in [MIN, MAX] after walking starts [s]; default: the walking policy's "
                      "training distribution (first push)")
        ->expected(2);
    falls->add_option("--push-dv", f->push_dv,
                      "Pushes by the velocity change they give the person and exo, uniform in [MIN, MAX] m/s (magnitude "
                      "= dv x mass / duration), so that outcomes are in doubt near the walker's boundary; default: "
                      "the walking policy's training magnitudes")
        ->expected(2);
    falls->add_option("--push-duration", f->push_duration,
                      "Push duration [s], (0, 1]; default: the walking policy's training pushes'");
    falls->add_option("--chunk", f->chunk, "Rollouts per rank between writes")->capture_default_str();
    falls->add_flag("--quiet", f->quiet, "No progress bar");
    f->profile.add(*falls);
    falls->add_option("--exo", f->exo,
                      "The exoskeleton the person wears, unpowered: none, sagittal or sagittal+frontal (default: the one "
                      "the walker was trained wearing). Give the device's, so that its predictor learns the person as "
                      "the device will dress them");
    return withDatasetPackCommand(*cmd, [f, commandLine]() {
        if (f->policy.empty())
            throw InputError("--policy: trained/walk does not exist yet: give a walking policy directory (e.g. "
                             "trained/walk) or 'standing'");
        if (f->samples < 1 || f->samples > 10000000)
            throw InputError(fmt::format("--samples = {}: expected 1..10000000", f->samples));
        learning::FallDatasetOptions opt;
        opt.seed = f->seed;
        opt.samples = f->samples;
        opt.horizon = f->horizon;
        opt.observe_window = f->window;
        opt.observations_per_rollout = f->per_push;
        opt.sensors.delay = f->delay;
        opt.chunk = f->chunk;
        opt.progress = !f->quiet;
        opt.command = commandLine;
        opt.commit = sourceCommit();
        model::delayInSteps(f->delay, 0.002, "--delay");
        const auto walker = makeFallWalker(f->policy, &opt.pushes, f->profile.get(), f->exo);
        if (!f->onset.empty()) {
            if (!(f->onset[0] >= 0.05 && f->onset[1] >= f->onset[0] && f->onset[1] <= 60))
                throw InputError(fmt::format("--push-onset {} {}: expected 0.05 <= MIN <= MAX <= 60 s", f->onset[0],
                                             f->onset[1]));
            opt.pushes.start_min = f->onset[0];
            opt.pushes.start_max = f->onset[1];
        }
        if (f->push_duration) {
            if (!(*f->push_duration > 0 && *f->push_duration <= 1))
                throw InputError(fmt::format("--push-duration = {} s: expected (0, 1] s", *f->push_duration));
            opt.pushes.duration = *f->push_duration;
        }
        if (!f->push_dv.empty()) {
            if (!(f->push_dv[0] >= 0 && f->push_dv[0] < f->push_dv[1] && f->push_dv[1] <= 10))
                throw InputError(fmt::format("--push-dv {} {}: expected 0 <= MIN < MAX <= 10 m/s", f->push_dv[0],
                                             f->push_dv[1]));
            const model::HumanExoSystem& sys = walker->getSystem();
            const double mass = sys.getHumanMass() + sys.getExoMass();
            opt.pushes.dv_min = f->push_dv[0];
            opt.pushes.dv_max = f->push_dv[1];
            opt.pushes.pushed_mass = mass;
            opt.pushes.magnitude_min = f->push_dv[0] * mass / opt.pushes.duration;
            opt.pushes.magnitude_max = f->push_dv[1] * mass / opt.pushes.duration;
        }
        const learning::FallDatasetSummary s = learning::generateFallDataset(*walker, opt, f->out);
        const auto& mpi = learning::MpiContext::get();
        if (mpi.isRoot())
            fmt::print("{}: {} samples ({} new, {} fell, {} already there) in {:.1f} s, {:.2f} samples/s on {} ranks\n",
                       f->out, s.total, s.written, s.fell, s.skipped, s.wall_seconds,
                       s.written / std::max(s.wall_seconds, 1e-9), mpi.getSize());
        return 0;
    });
}

}  // namespace exoguard::cli
