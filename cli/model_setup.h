// Building the model from the common flags (--model FILE, --model-config FILE, --exo VARIANT,
// --integrator, --substep).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/human_profile_flag.h"
#include "model/human_exo_system.h"

namespace exoguard::cli {

/// The human description a --model flag names: `model_file`, or the shipped kima port if empty.
std::string humanDescriptionFile(const std::string& model_file);

struct ModelFlags {
    std::string model_file;       ///< empty: --model-config's human_file, else the shipped kima port
    std::string model_config;     ///< a TOML file's [model] table (model::readModelConfigFile); empty: none
    std::string exo = "none";
    std::string integrator;       ///< empty: base's (the model's, or a walker's [env] integrator)
    double substep = 0;           ///< [s]; 0: base's
    HumanProfileFlag profile;     ///< --human-profile; not given: base's (the model's, or the walker's)
    void add(CLI::App& cmd);
    /// `base`, then --model-config's [model] table over it, then the flags given: --exo unless
    /// it was left to its default and the file sets the variant, --integrator and --substep when
    /// given, --model over the file's human_file.
    std::unique_ptr<model::HumanExoSystem> build(model::ModelConfig base = {}) const;

private:
    CLI::Option* m_exoOption = nullptr;
};

}  // namespace exoguard::cli
