// exoguard model: what the model is made of.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/model_setup.h"
#include "model/physiological_actuation.h"

namespace exoguard::cli {

namespace {

// The person's profile: for young and older, per coordinate and direction the peak torque (the
// bound's maximum over angle at zero speed), where it peaks, and the velocity curve; the time
// constants and the reflex delay.
nlohmann::ordered_json describeProfile(const model::HumanExoSystem& sys) {
    nlohmann::ordered_json j;
    j["profile"] = model::toString(sys.getHumanProfile());
    const model::PhysiologicalActuation* pa = sys.getPhysiologicalActuation();
    if (!pa) {
        j["description"] = "the paper's ideal joint servos: PD at every integrator stage, no delay, torque clamped at "
                           "the command's tau_max";
        return j;
    }
    const model::NeuromuscularProfile& p = pa->getProfile();
    j["sex"] = p.sex;
    j["age_group"] = p.age_group;
    j["strength_scale_mass_kg"] = p.mass;
    j["strength_scale_height_m"] = p.height;
    j["activation_time_s"] = p.activation_time;
    j["deactivation_time_s"] = p.deactivation_time;
    j["reflex_delay_s"] = p.reflex_delay;
    j["reflex_delay_applied_s"] = pa->getDelaySteps() * sys.getConfig().integrator.control_interval;
    j["intrinsic_stiffness_fraction"] = p.intrinsic_stiffness_fraction;
    j["intrinsic_damping_fraction"] = p.intrinsic_damping_fraction;
    const auto& coords = sys.getCoordinates();
    for (std::size_t i = 0; i < coords.size(); ++i) {
        auto gen = [&](const model::TorqueGenerator& g, double sign) {
            return nlohmann::ordered_json{
                {"peak_Nm", g.peak},
                {"peak_at_rad", g.c2 == 0 ? nlohmann::json(nullptr) : nlohmann::json(g.c3)},
                {"angle_curve_c2", g.c2},
                {"velocity_75pct_rad_per_s", g.c4},
                {"velocity_50pct_rad_per_s", g.c5},
                {"eccentric_c6", g.c6},
                {"bound_at_zero_angle_and_speed_Nm", model::strengthBound(g, 0.0, 0.0)},
                {"direction", sign > 0 ? "positive" : "negative"},
                {"source", g.source}};
        };
        j["joints"].push_back({{"coordinate", coords[i].name},
                               {"positive", gen(p.joints[i].positive, 1)},
                               {"negative", gen(p.joints[i].negative, -1)}});
    }
    return j;
}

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
        j["human_profile"] = describeProfile(*sys);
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
            printProfile(j["human_profile"]);
        }
        return 0;
    };
}

}  // namespace exoguard::cli
