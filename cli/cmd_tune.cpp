// exoguard tune: fit model parameters to reference data (validation/tuning.h, issue 10).
#include <iostream>

#include <fmt/format.h>

#include "experiments/clip_gait_trial.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "experiments/rollout_gait_trial.h"
#include "controllers/clip_tracking_controller.h"
#include "controllers/rollout.h"
#include "config/input_error.h"
#include "model/reference_motion.h"
#include "model/simulation.h"
#include "config/strict_toml.h"
#include "identification/tuning.h"

namespace exoguard::cli {

namespace {
struct TuneFlags {
    std::string config, out = "tune_out";
    bool no_figures = false;
};

/// The trial of one candidate model, as the config's `trial` says.
validation::GaitTrial buildTuneTrial(const validation::TuneConfig& config, const validation::TuneModel& m) {
    if (config.trial == "clip_inverse_dynamics") {
        model::ModelConfig cfg = m.config;
        cfg.contact.enabled = false;
        cfg.exo.variant = model::ExoVariant::None;
        model::HumanExoSystem sys(m.human, cfg);
        const auto clip = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
        return validation::makeClipGaitTrial(sys, clip, 2);
    }
    // clip_tracking: the PD tracking controller on the candidate model, from the clip's first frame.
    model::HumanExoSystem sys(m.human, m.config);
    const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
    SimTK::State s = sys.makeDefaultState();
    model::applyReferencePose(sys, ref.sample(0.0), s);
    controllers::ClipTrackingController human(ref, controllers::defaultPdGains());
    model::Simulation sim(sys);
    sim.initialize(s);
    controllers::RolloutOptions ro;
    ro.duration = config.duration;
    const auto r = controllers::runRollout(sim, human, nullptr, ro);
    return validation::makeRolloutGaitTrial(sys, r, {}, "clip tracking (tune)");
}
}  // namespace

Runner addTuneCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("tune", "Tune model parameters against reference data (Ipopt or CMA-ES)");
    auto f = std::make_shared<TuneFlags>();
    cmd->add_option("--config", f->config, "Tune config (TOML; see configs/)")->required();
    cmd->add_option("--out", f->out, "Output directory")->capture_default_str();
    cmd->add_flag("--no-figures", f->no_figures, "Skip gnuplot figures");
    return [f]() {
        checkOutputDirectory("--out", f->out);
        // The human file first (the config may name one), then the strict read against it.
        std::string humanFile = model::defaultHumanDescriptionPath();
        {
            const toml::table root = parseTomlFile(f->config);
            if (auto* h = root["human_file"].as_string()) humanFile = h->get();
        }
        validation::TuneModel base{model::loadHumanDescription(humanFile), {}};
        const validation::TuneConfig config = validation::readTuneConfig(f->config, base.human);
        const auto winter = validation::loadWinterReference(validation::getDefaultReferenceDataDir() /
                                                            "winter1991_normal_cadence.csv");
        const auto result = validation::runTuning(
            config, base, [&](const validation::TuneModel& m) { return buildTuneTrial(config, m); }, winter, std::cout);
        const int rc = validation::writeTuneOutputs(config, base, result, winter, f->out, !f->no_figures, std::cout,
                                                    std::cerr);
        std::cout << fmt::format("wrote {}/tuned_parameters.toml, model_tuned.toml (for --model-config), tune_result.json, index.html\n", f->out);
        return rc == 2 ? 2 : 0;
    };
}

}  // namespace exoguard::cli
