#include "cli/model_setup.h"

#include <fmt/format.h>

#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::cli {

std::string humanDescriptionFile(const std::string& model_file) {
    return model_file.empty() ? model::defaultHumanDescriptionPath() : model_file;
}

void ModelFlags::add(CLI::App& cmd) {
    cmd.add_option("--model", model_file, "Human model description (TOML); default: the kima port");
    cmd.add_option("--model-config", model_config,
                   "A TOML file whose [model] table sets model parameters over the defaults (human_file, "
                   "[model.exo], [model.contact], [model.limits], [model.integrator], [model.fall]; exoguard tune "
                   "writes one as model_tuned.toml); the other flags override it")
        ->check(CLI::ExistingFile);
    m_exoOption = cmd.add_option("--exo", exo, "Exoskeleton: none, sagittal or sagittal+frontal")->capture_default_str();
    cmd.add_option("--integrator", integrator,
                   "semi_explicit_euler (the model's default), implicit_damping_euler (friction and damping taken "
                   "implicitly: 2 ms sub-steps, bench/README.md), runge_kutta_merson or cpodes; default: the model's, "
                   "or the walking policy's [env] integrator");
    cmd.add_option("--substep", substep, "Fixed sub-step [s], a divisor of the 2 ms control interval; default: the "
                                         "model's 0.5 ms, or the walking policy's [env] substep");
    profile.add(cmd);
}

std::unique_ptr<model::HumanExoSystem> ModelFlags::build(model::ModelConfig cfg) const {
    bool fileSetsExo = false;
    if (!model_config.empty()) {
        model::readModelConfigFile(model_config, cfg);
        fileSetsExo = parseTomlFile(model_config)["model"]["exo"]["variant"].is_string();
    }
    // --exo's default (or the walker's or device's exo a command put there) gives way to the
    // file's variant; an --exo the user typed does not.
    const bool exoGiven = m_exoOption && m_exoOption->count() > 0;
    if (exoGiven || !fileSetsExo) cfg.exo.variant = model::parseExoVariant(exo, "--exo");
    if (auto p = profile.get()) cfg.human.profile = *p;
    if (!integrator.empty()) cfg.integrator.kind = model::parseIntegratorKind(integrator, "--integrator");
    if (substep != 0) {
        if (!(substep >= 1e-5 && substep <= cfg.integrator.control_interval))
            throw InputError(fmt::format("--substep = {} s: expected a value in [1e-05, {}] s", substep,
                                         cfg.integrator.control_interval));
        cfg.integrator.substep = substep;
    }
    model::validate(cfg);  // names --substep's value when it does not divide the control interval
    const std::string human = !model_file.empty() ? model_file : cfg.human_file;
    return std::make_unique<model::HumanExoSystem>(model::loadHumanDescription(humanDescriptionFile(human)), cfg);
}

}  // namespace exoguard::cli
