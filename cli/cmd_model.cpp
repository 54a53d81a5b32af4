// exoguard model: what the model is made of.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/model_setup.h"
#include "model/model_summary.h"

namespace exoguard::cli {

namespace {

void printProfile(const nlohmann::ordered_json& j) {
    fmt::print("  person: {}", j["profile"].get<std::string>());
    if (!j.contains("joints")) {
        fmt::print(" ({})\n", j["description"].get<std::string>());
        return;
    }
    fmt::print(" ({}, {}; strength scale {:.2f} kg, {:.3f} m), activation {:.0f}/{:.0f} ms, reflex delay {:.0f} ms\n",
               j["sex"].get<std::string>(), j["age_group"].get<std::string>(), j["strength_scale_mass_kg"].get<double>(),
               j["strength_scale_height_m"].get<double>(), 1e3 * j["activation_time_s"].get<double>(),
               1e3 * j["deactivation_time_s"].get<double>(), 1e3 * j["reflex_delay_applied_s"].get<double>());
    fmt::print("    {:<22} {:>9} {:>9}   (peak torque, N m)\n", "coordinate", "positive", "negative");
    for (const auto& c : j["joints"])
        fmt::print("    {:<22} {:>9.1f} {:>9.1f}\n", c["coordinate"].get<std::string>(), c["positive"]["peak_Nm"].get<double>(),
                   c["negative"]["peak_Nm"].get<double>());
}

}  // namespace

Runner addModelCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("model", "Describe the human and exoskeleton model");
    auto flags = std::make_shared<ModelFlags>();
    auto json = std::make_shared<bool>(false);
    flags->add(*cmd);
    cmd->add_flag("--json", *json, "Machine-readable output on stdout");
    return [flags, json]() {
        auto sys = flags->build();
        const auto& h = sys->getHuman();
        const nlohmann::json j = model::describeModel(*sys);
        const std::string exoName = j["exo"].get<std::string>();
        if (*json) {
            std::cout << j.dump(2) << "\n";
        } else {
            fmt::print("{} ({}), exo: {}\n", h.name, h.source, exoName);
            fmt::print("  DoF {} ({} actuated), human {:.3f} kg, exo {:.3f} kg, {} constraint equations\n",
                       sys->numHumanDofs(), model::HumanExoSystem::kNumActuated, sys->getHumanMass(),
                       sys->getExoMass(), sys->numConstraintEquations());
            for (const auto& b : h.bodies)
                fmt::print("  {:<12} {:>8.4f} kg  {:<9} {}\n", b.name, b.mass, model::toString(b.joint),
                           b.coordinates.size());
            printProfile(j["human_profile"]);
        }
        return 0;
    };
}

}  // namespace exoguard::cli
