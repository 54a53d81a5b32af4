// exoguard validate: the validation suites and their report.
#include <iostream>

#include <fmt/format.h>

#include "cli/clip_trial.h"
#include "cli/commands.h"
#include "cli/model_setup.h"
#include "cli/policy_setup.h"
#include "cli/rollout_trial.h"
#include "controllers/rollout.h"
#include "learning/exported_policy.h"
#include "learning/walk_task.h"
#include "model/input_error.h"
#include "validation/experiment_suites.h"
#include "validation/gait_suites.h"

namespace exoguard::cli {

namespace {
struct ValidateFlags {
    std::string motion, policy, model_file, out = "validation_report";
    std::vector<std::string> suites;
    bool no_figures = false;
    validation::ExperimentSuiteOptions experiments;  // the stability, timing, torques and design suites
};
}  // namespace

Runner addValidateCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("validate", "Compare a gait with the literature; write an HTML report");
    auto f = std::make_shared<ValidateFlags>();
    auto* motion = cmd->add_option("--motion", f->motion, "A GaitTrial CSV (validation/gait_trial.h) to validate");
    cmd->add_option("--policy", f->policy, "A trained walking policy directory")->excludes(motion);
    cmd->add_option("--suite", f->suites, "Run only this suite (repeatable); default: all");
    cmd->add_option("--out", f->out, "Report directory")->capture_default_str();
    cmd->add_flag("--no-figures", f->no_figures, "Skip gnuplot figures");
    // Only with --policy: the clip's table is retargeted to the default model's dimensions, so its
    // pelvis path floats or sinks on another model and its gait events (hence every curve) shift.
    cmd->add_option("--model", f->model_file,
                    "Human model description (TOML, e.g. from exoguard scale) that the --policy walks; default: the kima port")
        ->needs("--policy");
    // The paper's experiments (validation/experiment_suites.h); --policy is their walking policy too.
    auto& ex = f->experiments;
    ex.region.threads = 2;
    cmd->add_option("--device", ex.device,
                    "Recovery device of the stability, timing and torques suites (default: trained/recovery-imu+encoder-sagittal)");
    cmd->add_option("--device-root", ex.device_root,
                    "Folder of the design suite's six devices recovery-SENSORS-ACTUATION (default: trained)");
    cmd->add_option("--stability-directions", ex.region.directions, "Directions of every stability region")
        ->capture_default_str();
    cmd->add_option("--stability-resolution", ex.region.resolution_N, "Magnitude resolution of the regions [N]")
        ->capture_default_str();
    cmd->add_option("--stability-max", ex.region.max_magnitude_N, "Largest push of the regions [N]")->capture_default_str();
    cmd->add_option("--stability-warmup", ex.region.warmup, "Walking before the pushed swing or cycle may start [s]")
        ->capture_default_str();
    cmd->add_option("--stability-settle", ex.region.settle, "Walking after a push that counts as survived [s]")
        ->capture_default_str();
    cmd->add_option("--stability-threads", ex.region.threads, "Simulations in parallel")->capture_default_str();
    cmd->add_option("--torque-trials", ex.torque_trials, "Random pushes of the torques suite")->capture_default_str();
    return [f]() {
        const std::string humanFile = humanDescriptionFile(f->model_file);
        validation::ValidateOptions opt;
        opt.out_dir = f->out;
        opt.suites = f->suites;
        opt.make_figures = !f->no_figures;
        validation::ExperimentSuiteOptions ex = f->experiments;
        if (!f->policy.empty()) ex.walk_policy = f->policy;
        if (ex.torque_trials < 1 || ex.torque_trials > 10000)
            throw InputError(fmt::format("--torque-trials = {}: expected 1..10000", ex.torque_trials));
        const auto experiments = validation::makeExperimentSuites(ex);
        if (!f->motion.empty()) {
            opt.motion = f->motion;
            validation::GaitTrial trial;
            try {
                trial = validation::readGaitTrialCsv(f->motion);
            } catch (const InputError& e) {
                std::cerr << "exoguard validate: error: " << e.what() << '\n';
                return 2;
            }
            opt.motion = f->motion + " (" + trial.name + ")";
            return validation::validateGaitTrial(trial, opt, std::cout, std::cerr, experiments);
        }
        if (!f->policy.empty()) {
            // 20 s of the policy walking from the clip's first frame, with four sagittal pushes of
            // different magnitudes, alternately forward and backward, 4 s apart: the foot-placement
            // suite compares the steps after each with the reference model (issue 5).
            const WalkingPolicy loaded = loadWalkingPolicy(f->policy);
            const learning::ExportedPolicy& policy = loaded.policy;
            const learning::WalkTaskConfig& task = loaded.task;
            model::ModelConfig mc;
            mc.exo.variant = model::parseExoVariant(task.exo, "[env] exo");
            model::HumanExoSystem sys(model::loadHumanDescription(humanFile), mc);
            const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
            SimTK::State s = sys.makeDefaultState();
            model::applyReferencePose(sys, ref.sample(0.0), s);
            learning::WalkPolicyController ctrl(sys, ref, policy, task);
            model::Simulation sim(sys);
            sim.initialize(s);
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
            const auto r = controllers::runRollout(sim, ctrl, nullptr, ro);
            if (r.fell) std::cerr << fmt::format("note: the policy fell at {:.2f} s ({}); validating what it walked\n",
                                                 r.fall_time, r.fall_reason);
            opt.motion = "walking policy " + f->policy + " (20 s from the clip's first frame; pushes 75 N forward at 4 s, 150 N backward at 8 s, 225 N forward at 12 s, 300 N backward at 16 s, 50 ms each)";
            return validation::validateGaitTrial(makeRolloutGaitTrial(sys, r, ro.pushes, opt.motion), opt, std::cout, std::cerr,
                                               experiments);
        }
        // The best motion the project has today: the retargeted clip and its inverse dynamics.
        model::ModelConfig cfg;
        cfg.contact.enabled = false;
        model::HumanExoSystem sys(model::loadHumanDescription(humanFile), cfg);
        const auto clip = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
        opt.motion = "retargeted DeepMimic walking clip (" + model::ReferenceMotion::defaultTablePath() + ")";
        return validation::validateGaitTrial(makeClipGaitTrial(sys, clip), opt, std::cout, std::cerr, experiments);
    };
}

}  // namespace exoguard::cli
