// exoguard validate: the validation suites and their report.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/clip_gait_trial.h"
#include "cli/artifact_dir.h"
#include "cli/commands.h"
#include "cli/silenced_streams.h"
#include "cli/human_profile_flag.h"
#include "cli/flag_checks.h"
#include "cli/model_setup.h"
#include "cli/motion_viewer.h"
#include "cli/policy_setup.h"
#include "cli/source_commit.h"
#include "experiments/rollout_gait_trial.h"
#include "controllers/rollout.h"
#include "rl/exported_policy.h"
#include "rl/mpi_context.h"
#include "tasks/walk/walk_task.h"
#include "tasks/walk/walker_scene.h"
#include "config/input_error.h"
#include "experiments/experiment_suites.h"
#include "experiments/stability_experiment.h"
#include "validation/gait_suites.h"
#include "validation/trial_summary.h"

namespace exoguard::cli {

namespace {
struct ValidateFlags {
    std::string motion, policy, model_file, out = "validation_report";
    std::vector<std::string> suites;
    bool no_figures = false;
    bool quiet = false;
    bool clip = false;  // the retargeted clip instead of the shipped walker
    const CLI::Option* threadsOption = nullptr;  // --stability-threads, to know whether it was given
    int trials = 1;  // start phases of the policy's trial
    validation::ExperimentSuiteOptions experiments;  // the stability, timing, torques and design suites
    HumanProfileFlag profile;
    std::string command_line;  // of this run, for the motion viewer's metadata
};

// 20 s of the policy walking from `start_phase` (fraction of the clip's cycle), with four sagittal
// pushes of different magnitudes, alternately forward and backward, 4 s apart: the foot-placement
// suite compares the steps after each with the reference model (issue 5). A non-empty `viewer` gets
// the walk as body poses with the 3-D viewer (cli/motion_viewer.h); `viewerCopied` says whether the
// viewer's page is there to link from the report.
validation::GaitTrial runPolicyTrial(const std::string& humanFile, const std::string& dir, const learning::WalkerPolicy& loaded,
                                     double start_phase, std::string& motion, const std::filesystem::path& viewer = {},
                                     const std::string& commandLine = {}, bool* viewerCopied = nullptr) {
    const learning::WalkTaskConfig& task = loaded.task;
    learning::WalkerSceneOptions so;
    so.human_file = humanFile;
    const learning::WalkerScene scene(loaded, so);
    const model::HumanExoSystem& sys = scene.getSystem();
    const double start = start_phase * scene.getPeriod();
    const auto ctrl = scene.makeWalker(start);
    model::Simulation sim(sys);
    sim.initialize(scene.makeStartState(start));
    controllers::RolloutOptions ro;
    ro.duration = 20.0;
    const double kMagnitudes[4] = {75.0, 150.0, 225.0, 300.0};
    for (int k = 0; k < 4; ++k) {
        model::Push p;
        p.magnitude = kMagnitudes[k];
        p.direction = k % 2 == 0 ? 0.0 : SimTK::Pi;
        p.start = 4.0 + 4.0 * k;
        p.duration = 0.050;
        ro.pushes.push_back(p);
    }
    const auto r = controllers::runRollout(sim, *ctrl, nullptr, ro);
    const std::string from = start_phase == 0 ? std::string("the clip's first frame")
                                              : fmt::format("{:.0f} % of the clip's cycle", 100 * start_phase);
    if (r.fell)
        std::cerr << fmt::format("note: the policy started at {} fell at {:.2f} s ({}); validating what it walked\n",
                                 from, r.fall_time, r.fall_reason);
    // A policy whose reference phase is reset at its landings says so: its gait depends on it.
    const std::string sync = task.phase_sync == learning::WalkTaskConfig::PhaseSync::kTouchdown
                                 ? fmt::format("; its phase reset at each landing, {} of {} landings", ctrl->getTask().getPhaseResets(),
                                               ctrl->getTask().getPhaseResets() + ctrl->getTask().getPhaseResetsSkipped())
                                 : std::string();
    // The simulation it ran on, when not the model's default (the gait depends on it: bench/README.md,
    // "Implicit damping").
    const model::IntegratorConfig& ic = sys.getConfig().integrator;
    const std::string integ = ic.kind == model::IntegratorConfig{}.kind && ic.substep == model::IntegratorConfig{}.substep
                                  ? std::string()
                                  : fmt::format("; simulated by {} at {:g} ms", model::toString(ic.kind), 1e3 * ic.substep);
    motion = fmt::format("walking policy {} (20 s from {}; pushes 75 N forward at 4 s, 150 N backward at 8 s, 225 N "
                         "forward at 12 s, 300 N backward at 16 s, 50 ms each{}{})",
                         dir, from, sync, integ);
    if (!viewer.empty()) {
        std::filesystem::create_directories(viewer);
        controllers::MotionBodiesInfo info;
        info.label = "walking policy " + dir + fmt::format(" (20 s from {}, four pushes)", from);
        info.command = commandLine;
        info.commit = sourceCommit();
        const bool copied = writeMotionViewer(viewer, sys, r.steps, ro.pushes, info, std::cerr);
        if (viewerCopied) *viewerCopied = copied;
    }
    return validation::makeRolloutGaitTrial(sys, r, ro.pushes, motion);
}

// The selected suites that judge the gait (not the experiments). No names and `any` true: every gait
// suite (nothing was selected).
struct GaitSelection {
    std::vector<std::string> names;
    bool any = true;  // false: only experiment suites were selected
};
GaitSelection selectGaitSuites(const std::vector<std::string>& suites,
                               const std::vector<std::shared_ptr<const validation::Suite>>& experiments) {
    GaitSelection g;
    for (const std::string& name : suites) {
        const bool isExperiment = std::any_of(experiments.begin(), experiments.end(),
                                              [&](const auto& e) { return e->getName() == name; });
        if (!isExperiment) g.names.push_back(name);
    }
    g.any = suites.empty() || !g.names.empty();
    return g;
}

// The clip, or with @p task the reference its walker imitates (the clip scaled for its gait).
validation::GaitTrial makeDefaultClipTrial(const std::string& humanFile, const learning::WalkTaskConfig* task = nullptr) {
    model::ModelConfig cfg;
    cfg.contact.enabled = false;
    model::HumanExoSystem sys(model::loadHumanDescription(humanFile), cfg);
    const auto clip = task ? learning::loadWalkReference(sys, *task)
                           : model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    return validation::makeClipGaitTrial(sys, clip);
}

// A walking policy imitates the clip: the same gait checks on the clip (its own report in
// OUT/reference_clip) go beside the policy's, so a reader sees which failures the reference itself
// has. None for a scaled model (the clip's table is retargeted to the default one) or when only
// experiments are selected. @return nullopt, or the baseline; exit code 2 in `rc` on bad input.
std::optional<validation::Baseline> validateClipBaseline(const std::string& humanFile, const ValidateFlags& f,
                                                         const validation::ValidateOptions& opt,
                                                         const GaitSelection& gait, const learning::WalkTaskConfig& task,
                                                         int& rc) {
    rc = 0;
    if (!f.model_file.empty() || !gait.any) return std::nullopt;
    validation::ValidateOptions o = opt;
    o.progress = false;  // the clip's baseline beside the policy: the policy's run reports progress
    o.out_dir = std::filesystem::path(opt.out_dir) / "reference_clip";
    o.shown_dir = validation::shownPath(opt, o.out_dir);
    o.suites = gait.names;
    o.baseline.reset();
    o.title = "ExoGuard validation: the clip the walking policy imitates";
    o.motion = "retargeted DeepMimic walking clip (" + model::ReferenceMotion::defaultTablePath() + ")" +
               (task.reference_stride_scale != 1.0 || task.reference_cadence_scale != 1.0
                    ? fmt::format(" with the walker's gait scales (steps x{}, cadence x{})", task.reference_stride_scale,
                                  task.reference_cadence_scale)
                    : std::string()) +
               ", joint moments by inverse dynamics";
    std::ostringstream table;  // the policy's table is the one printed
    rc = validation::validateGaitTrial(makeDefaultClipTrial(humanFile, &task), o, table, std::cerr, {});
    if (rc == 2) return std::nullopt;
    rc = 0;
    const auto outcomes = validation::readCheckOutcomes(o.out_dir / "metrics.json");
    const int passed = static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(), [](const auto& c) { return c.pass; }));
    std::cout << fmt::format("the clip the policy imitates, on the same gait checks: {} of {} passed; report {}\n",
                             passed, outcomes.size(), validation::shownPath(o, o.out_dir / "index.html").string());
    return validation::makeBaseline("the clip", "reference_clip/index.html", outcomes);
}

// --trials N: the policy's trial from N start phases k/N of the clip's cycle. The first is the main
// report in --out (with the experiment suites, if selected: they do not depend on the trial); the
// others run the selected gait suites into --out/trials/phase_PP. Then the spread of every check.
int validateTrials(const ValidateFlags& f, const std::string& humanFile, const learning::WalkerPolicy& loaded,
                   validation::ValidateOptions opt, const std::vector<std::shared_ptr<const validation::Suite>>& experiments) {
    const GaitSelection gait = selectGaitSuites(f.suites, experiments);
    const std::vector<std::string>& gaitSuites = gait.names;
    if (!gait.any) {
        std::cerr << fmt::format("exoguard validate: error: --trials {}: the selected suites ({}) are experiments, "
                                 "which do not depend on the start phase; select a gait suite or use --trials 1\n",
                                 f.trials, fmt::join(f.suites, ", "));
        return 2;
    }
    int clipRc = 0;
    const std::optional<validation::Baseline> clip = validateClipBaseline(humanFile, f, opt, gait, loaded.task, clipRc);
    if (clipRc == 2) return 2;
    std::vector<std::string> labels, links;
    std::vector<std::vector<validation::CheckOutcome>> outcomes;
    int worst = 0;
    for (int k = 0; k < f.trials; ++k) {
        const double phase = static_cast<double>(k) / f.trials;
        const std::string label = fmt::format("phase_{:02.0f}", 100 * phase);
        validation::ValidateOptions o = opt;
        std::string motion;
        bool viewer = false;
        const validation::GaitTrial trial = runPolicyTrial(humanFile, f.policy, loaded, phase, motion,
                                                           k == 0 ? opt.out_dir / "viewer" : std::filesystem::path(),
                                                           f.command_line, &viewer);
        o.motion = motion;
        if (viewer) o.motion_viewer = "viewer/viewer.html";
        std::cout << fmt::format("\n== trial {} of {}: start at {:.0f} % of the clip's cycle ==\n", k + 1, f.trials,
                                 100 * phase);
        int rc;
        o.baseline = clip;
        if (k == 0) {
            rc = validation::validateGaitTrial(trial, o, std::cout, std::cerr, experiments);
        } else {
            o.out_dir = std::filesystem::path(opt.out_dir) / "trials" / label;
            o.shown_dir = validation::shownPath(opt, o.out_dir);
            o.suites = gaitSuites;
            if (o.baseline) o.baseline->link = "../../reference_clip/index.html";
            rc = validation::validateGaitTrial(trial, o, std::cout, std::cerr, {});
        }
        if (rc == 2) return 2;
        worst = std::max(worst, rc);
        labels.push_back(label);
        links.push_back(k == 0 ? "index.html" : "trials/" + label + "/index.html");
        outcomes.push_back(validation::readCheckOutcomes(o.out_dir / "metrics.json"));
    }
    validation::TrialSummary summary = validation::summarizeTrials(labels, outcomes);
    summary.baseline = clip;
    validation::writeTrialSummary(summary, opt.out_dir, std::cout, links, validation::shownPath(opt, opt.out_dir));
    return summary.passed && worst == 0 ? 0 : 1;
}

}  // namespace

// The report of the flags' motion, policy or clip into opt.out_dir: 0 all checks pass, 1 one
// fails, 2 bad input.
int writeReport(const ValidateFlags& f, const std::string& humanFile, validation::ValidateOptions opt,
                const std::vector<std::shared_ptr<const validation::Suite>>& experiments);

Runner addValidateCommand(CLI::App& app, const std::string& commandLine) {
    auto* cmd = app.add_subcommand("validate", "Compare a gait with the literature; write an HTML report");
    auto f = std::make_shared<ValidateFlags>();
    f->command_line = commandLine;
    auto* motion = cmd->add_option("--motion", f->motion, "A GaitTrial CSV (validation/gait_trial.h) to validate");
    f->profile.add(*cmd);
    auto* policy = cmd->add_option("--policy", f->policy,
                                   "A trained walking policy directory; default: the shipped trained/walk when it "
                                   "exists, else the clip (--clip)")
                       ->excludes(motion);
    cmd->add_flag("--clip", f->clip,
                  "Validate the retargeted DeepMimic clip (joint moments by inverse dynamics) instead of a walker")
        ->excludes(motion)
        ->excludes(policy);
    cmd->add_option("--trials", f->trials,
                    "Validate the policy's trial from this many start phases k/N of the clip's cycle and report "
                    "the spread of every check (trials_summary.json); 1: from the first frame only")
        ->capture_default_str();
    cmd->add_option("--suite", f->suites, "Run only this suite (repeatable); default: all");
    cmd->add_option("--out", f->out, "Report directory")->capture_default_str();
    cmd->add_flag("--no-figures", f->no_figures, "Skip gnuplot figures");
    cmd->add_flag("--quiet", f->quiet, "No progress lines on stderr (suite k of N, its time, the time elapsed)");
    // Only with --policy: the clip's table is retargeted to the default model's dimensions, so its
    // pelvis path floats or sinks on another model and its gait events (hence every curve) shift.
    cmd->add_option("--model", f->model_file,
                    "Human model description (TOML, e.g. from exoguard scale) that the walking policy walks; default: "
                    "the kima port");
    // The paper's experiments (validation/experiment_suites.h); --policy is their walking policy too.
    auto& ex = f->experiments;
    ex.region.threads = defaultThreadsPerRank(1);  // validate runs on one process
    cmd->add_option("--device", ex.device,
                    "Recovery device of the stability, timing and torques suites (default: trained/recovery-imu+encoder-sagittal)");
    cmd->add_option("--device-root", ex.device_root,
                    "Folder of the design suite's six devices recovery-SENSORS-ACTUATION (default: trained)");
    cmd->add_option("--stability-directions", ex.region.directions, "Directions of every stability region")
        ->capture_default_str();
    cmd->add_option("--stability-resolution", ex.region.resolution_N, "Magnitude resolution of the regions [N]")
        ->capture_default_str();
    cmd->add_option("--stability-max", ex.region.max_magnitude_N, "Largest push of the regions [N]")->capture_default_str();
    cmd->add_option("--stability-ladder-step", ex.region.ladder_step_N,
                    "Ladder step of the regions' search [N] (exoguard stability --ladder-step); 0: bisection")
        ->capture_default_str();
    cmd->add_option("--stability-warmup", ex.region.warmup, "Walking before the pushed swing or cycle may start [s]")
        ->capture_default_str();
    cmd->add_option("--stability-repeats", ex.region.repeats,
                    "Pushes per magnitude and direction of every region (odd, 1-9), onsets spread over "
                    "+-(--stability-jitter); a magnitude survives when most do (exoguard stability --repeats)")
        ->capture_default_str();
    cmd->add_option("--stability-jitter", ex.region.jitter_s, "Largest onset shift of the repeats [s], (0, 0.05]")
        ->capture_default_str();
    cmd->add_option("--stability-settle", ex.region.settle, "Walking after a push that counts as survived [s]")
        ->capture_default_str();
    f->threadsOption =
        cmd->add_option("--stability-threads", ex.region.threads,
                        "Simulations in parallel on each rank (default: the machine's cores shared by the ranks)")
            ->capture_default_str();
    cmd->add_option("--stability-onsets", ex.stability_onsets,
                    "The stability suite's with/without pair at this many successive left swings; its paper check on "
                    "the mean area change (each region costs about as much as one)")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    cmd->add_option("--timing-onsets", ex.timing_onsets,
                    "The timing suite's regions at this many successive left swings; its checks on the mean areas")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    cmd->add_option("--design-onsets", ex.design_onsets,
                    "The design suite's regions (the walker alone and six devices) at this many successive left "
                    "swings; its findings on the mean areas and mean boundaries")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    cmd->add_option("--older-onsets", ex.older_onsets,
                    "The older suite's with/without pairs (young and older person) at this many successive left swings")
        ->check(CLI::Range(2, 20))
        ->capture_default_str();
    cmd->add_option("--older-policy", ex.older_walk_policy,
                    "The older suite's walker of the older person (default: trained/walk-older); the young person is "
                    "--policy");
    cmd->add_option("--older-device", ex.older_device,
                    "The older person's default device (default: trained/older/recovery-imu+encoder-sagittal)");
    cmd->add_option("--torque-trials", ex.torque_trials, "Random pushes of the torques suite")->capture_default_str();
    return [f]() {
        checkOutputDirectory("--out", f->out);
        // Under mpirun the stability regions (nearly all of the work) are spread over the ranks by
        // direction, as `exoguard stability` does, and every rank ends with the whole regions; the
        // rest is computed on every rank alike. Rank 0 alone writes the report and prints.
        const bool distributed = validation::isLaunchedWithSeveralRanks();
        const bool root = !distributed || learning::MpiContext::get().isRoot();
        if (distributed) {
            f->experiments.region.use_mpi = true;
            if (f->threadsOption->count() == 0)
                f->experiments.region.threads = defaultThreadsPerRank(learning::MpiContext::get().getSize());
        }
        std::optional<TempDir> rankScratch;
        std::optional<SilencedStandardStreams> silence;
        if (!root) {
            rankScratch.emplace(std::filesystem::temp_directory_path(), "exoguard-validate-rank", "validate");
            f->out = (rankScratch->path() / "report").string();
            f->no_figures = true;
            f->quiet = true;
            silence.emplace();
        }
        // The shipped walker is what `exoguard validate` validates unless told otherwise.
        if (f->motion.empty() && f->policy.empty() && !f->clip) f->policy = shippedWalkingPolicy();
        if (f->policy.empty() && f->trials != 1)
            throw InputError(fmt::format("--trials = {}: needs a walking policy (--policy DIR, or a shipped "
                                         "trained/walk); a motion or the clip is one trial", f->trials));
        if (f->policy.empty() && !f->model_file.empty())
            throw InputError(fmt::format("--model {}: needs a walking policy (--policy DIR, or a shipped trained/walk): "
                                         "the clip's table is retargeted to the default model", f->model_file));
        const std::string humanFile = humanDescriptionFile(f->model_file);
        validation::ValidateOptions opt;
        opt.out_dir = f->out;
        opt.suites = f->suites;
        opt.make_figures = !f->no_figures;
        opt.progress = !f->quiet;
        opt.write_motion = [](const std::filesystem::path& dir, const validation::SectionMotion& m) {
            return writeMotionViewer(dir, m.files, std::cerr);
        };
        validation::ExperimentSuiteOptions ex = f->experiments;
        if (!f->policy.empty()) ex.walk_policy = f->policy;
        ex.human_profile = f->profile.get();
        if (f->trials < 1 || f->trials > 20)
            throw InputError(fmt::format("--trials = {}: expected 1..20", f->trials));
        if (ex.torque_trials < 1 || ex.torque_trials > 10000)
            throw InputError(fmt::format("--torque-trials = {}: expected 1..10000", ex.torque_trials));
        validation::checkRegionOptions(ex.region, "--stability-");  // bad input before any work, not a failed check
        const auto experiments = validation::makeExperimentSuites(ex);
        // The report is written into a temporary folder beside --out and moved in when whole
        // (exit 0 or 1); on bad input (2) or an error nothing is left there. Messages name --out.
        const std::filesystem::path dest = std::filesystem::absolute(f->out);
        std::filesystem::create_directories(dest.parent_path());
        TempDir tmp(dest.parent_path(), dest.filename().string(), "--out");
        opt.out_dir = tmp.path();
        opt.shown_dir = f->out;
        const int rc = writeReport(*f, humanFile, opt, experiments);
        if (rc == 0 || rc == 1) moveEntriesInto(tmp, dest);
        return rc;
    };
}

int writeReport(const ValidateFlags& f, const std::string& humanFile, validation::ValidateOptions opt,
                const std::vector<std::shared_ptr<const validation::Suite>>& experiments) {
    if (!f.motion.empty()) {
        opt.motion = f.motion;
        validation::GaitTrial trial;
        try {
            trial = validation::readGaitTrialCsv(f.motion);
        } catch (const InputError& e) {
            std::cerr << "exoguard validate: error: " << e.what() << '\n';
            return 2;
        }
        opt.motion = f.motion + " (" + trial.name + ")";
        return validation::validateGaitTrial(trial, opt, std::cout, std::cerr, experiments);
    }
    if (!f.policy.empty()) {
        const learning::WalkerPolicy loaded = learning::loadWalkerPolicy(f.policy, f.profile.get());
        if (f.trials == 1) {
            int clipRc = 0;
            opt.baseline =
                validateClipBaseline(humanFile, f, opt, selectGaitSuites(f.suites, experiments), loaded.task, clipRc);
            if (clipRc == 2) return 2;
            std::string motion;
            bool viewer = false;
            const validation::GaitTrial trial = runPolicyTrial(humanFile, f.policy, loaded, 0.0, motion,
                                                               opt.out_dir / "viewer", f.command_line, &viewer);
            opt.motion = motion;
            if (viewer) opt.motion_viewer = "viewer/viewer.html";
            return validation::validateGaitTrial(trial, opt, std::cout, std::cerr, experiments);
        }
        return validateTrials(f, humanFile, loaded, opt, experiments);
    }
    // The best motion the project has today: the retargeted clip and its inverse dynamics.
    opt.motion = "retargeted DeepMimic walking clip (" + model::ReferenceMotion::defaultTablePath() + ")";
    return validation::validateGaitTrial(makeDefaultClipTrial(humanFile), opt, std::cout, std::cerr, experiments);
}

}  // namespace exoguard::cli
