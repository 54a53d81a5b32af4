// Shared helpers for the model tests: building systems and stepping them.
#pragma once

#include <memory>

#include "model/human_exo_system.h"
#include "model/simulation.h"

namespace exoguard::test {

/// The paper profile's model configuration: the model tests check the ideal servo's law (the
/// physiological profiles have their own, test_human_profile.cpp).
inline model::ModelConfig paperConfig() {
    model::ModelConfig c;
    c.human.profile = model::HumanProfile::Paper;
    return c;
}

inline std::unique_ptr<model::HumanExoSystem> makeSystem(model::ModelConfig cfg = paperConfig()) {
    return std::make_unique<model::HumanExoSystem>(
        model::loadHumanDescription(std::string(EXOGUARD_SOURCE_DIR) + "/model/data/kima_human.toml"), cfg);
}

inline model::ModelConfig withExo(model::ExoVariant v) {
    model::ModelConfig c = paperConfig();
    c.exo.variant = v;
    return c;
}

/// Relative-plus-absolute closeness (Simbody's numericallyEqual style).
inline bool near(double a, double b, double rel, double abs = 0) {
    return std::abs(a - b) <= abs + rel * std::max(std::abs(a), std::abs(b));
}

}  // namespace exoguard::test
