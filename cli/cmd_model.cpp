// exoguard model: what the model is made of.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/model_setup.h"

namespace exoguard::cli {

Runner addModelCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("model", "Describe the human and exoskeleton model");
    auto flags = std::make_shared<ModelFlags>();
    auto json = std::make_shared<bool>(false);
    flags->add(*cmd);
    cmd->add_flag("--json", *json, "Machine-readable output on stdout");
    return [flags, json]() {
        auto sys = flags->build();
        const auto& h = sys->getHuman();
        nlohmann::json j;
        j["model"] = h.name;
        j["source"] = h.source;
        const std::string exoName = model::toString(sys->getConfig().exo.variant);  // --model-config may set it
        j["exo"] = exoName;
        j["dof"] = sys->numHumanDofs();
        j["actuated_dof"] = model::HumanExoSystem::kNumActuated;
        j["system_mobilities"] = sys->getMatter().getNumMobilities();
        j["human_mass_kg"] = sys->getHumanMass();
        j["exo_mass_kg"] = sys->getExoMass();
        j["exo_actuators"] = sys->numExoActuators();
        j["exo_torque_limit_Nm"] = sys->getConfig().exo.torque_limit;
        j["parameters"] = model::getModelParameters(sys->getConfig());  // by setModelParameter path, SI
        j["constraint_equations"] = sys->numConstraintEquations();
        for (const auto& b : h.bodies) {
            const auto I = model::boxInertia(b.mass, b.inertia_box);
            j["bodies"].push_back({{"name", b.name}, {"mass_kg", b.mass}, {"com_m", b.p_BCom},
                                   {"inertia_kg_m2", {{"xx", I[0]}, {"yy", I[1]}, {"zz", I[2]}}},
                                   {"parent", b.parent}});
            nlohmann::json joint{{"name", b.name + "_joint"}, {"type", model::toString(b.joint)},
                                 {"parent", b.parent}, {"child", b.name},
                                 {"dof", b.joint == model::JointType::Free ? 6 : static_cast<int>(b.coordinates.size())}};
            for (const auto& c : b.coordinates)
                joint["coordinates"].push_back({{"name", c.name}, {"axis", c.axis},
                                                {"limits_rad", {c.range_low, c.range_high}},
                                                {"damping_Nms_per_rad", c.damping}});
            j["joints"].push_back(joint);
        }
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
        }
        return 0;
    };
}

}  // namespace exoguard::cli
