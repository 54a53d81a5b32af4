#include "cli/model_setup.h"

namespace exoguard::cli {

std::string humanDescriptionFile(const std::string& model_file) {
    return model_file.empty() ? model::defaultHumanDescriptionPath() : model_file;
}

void ModelFlags::add(CLI::App& cmd) {
    cmd.add_option("--model", model_file, "Human model description (TOML); default: the kima port");
    cmd.add_option("--exo", exo, "Exoskeleton: none, sagittal or sagittal+frontal")->capture_default_str();
}

std::unique_ptr<model::HumanExoSystem> ModelFlags::build() const {
    model::ModelConfig cfg;
    cfg.exo.variant = model::parseExoVariant(exo, "--exo");
    return std::make_unique<model::HumanExoSystem>(model::loadHumanDescription(humanDescriptionFile(model_file)), cfg);
}

}  // namespace exoguard::cli
