// Building the model from the common flags (--model FILE, --exo VARIANT).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "model/human_exo_system.h"

namespace exoguard::cli {

/// The human description a --model flag names: `model_file`, or the shipped kima port if empty.
std::string humanDescriptionFile(const std::string& model_file);

struct ModelFlags {
    std::string model_file;       ///< empty: the shipped kima port
    std::string exo = "none";
    std::string integrator;       ///< empty: base's (the model's, or a walker's [env] integrator)
    double substep = 0;           ///< [s]; 0: base's
    void add(CLI::App& cmd);
    /// `base` with the flags applied: --exo always, --integrator and --substep when given.
    std::unique_ptr<model::HumanExoSystem> build(model::ModelConfig base = {}) const;
};

}  // namespace exoguard::cli
