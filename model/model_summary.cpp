#include "model/model_summary.h"

#include "model/human_profile.h"
#include "model/model_config.h"
#include "model/model_description.h"
#include "model/physiological_actuation.h"

namespace exoguard::model {

nlohmann::ordered_json describeHumanProfile(const HumanExoSystem& sys) {
    nlohmann::ordered_json j;
    j["profile"] = toString(sys.getHumanProfile());
    const PhysiologicalActuation* pa = sys.getPhysiologicalActuation();
    if (!pa) {
        j["description"] = "the paper's ideal joint servos: PD at every integrator stage, no delay, torque clamped at "
                           "the command's tau_max";
        return j;
    }
    const NeuromuscularProfile& p = pa->getProfile();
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
        auto gen = [&](const TorqueGenerator& g, double sign) {
            return nlohmann::ordered_json{
                {"peak_Nm", g.peak},
                {"peak_at_rad", g.c2 == 0 ? nlohmann::json(nullptr) : nlohmann::json(g.c3)},
                {"angle_curve_c2", g.c2},
                {"velocity_75pct_rad_per_s", g.c4},
                {"velocity_50pct_rad_per_s", g.c5},
                {"eccentric_c6", g.c6},
                {"bound_at_zero_angle_and_speed_Nm", strengthBound(g, 0.0, 0.0)},
                {"direction", sign > 0 ? "positive" : "negative"},
                {"source", g.source}};
        };
        j["joints"].push_back({{"coordinate", coords[i].name},
                               {"positive", gen(p.joints[i].positive, 1)},
                               {"negative", gen(p.joints[i].negative, -1)}});
    }
    return j;
}

nlohmann::json describeModel(const HumanExoSystem& sys) {
    const auto& h = sys.getHuman();
    nlohmann::json j;
    j["model"] = h.name;
    j["source"] = h.source;
    const std::string exoName = toString(sys.getConfig().exo.variant);  // --model-config may set it
    j["exo"] = exoName;
    j["dof"] = sys.numHumanDofs();
    j["actuated_dof"] = HumanExoSystem::kNumActuated;
    j["system_mobilities"] = sys.getMatter().getNumMobilities();
    j["human_mass_kg"] = sys.getHumanMass();
    j["exo_mass_kg"] = sys.getExoMass();
    j["exo_actuators"] = sys.numExoActuators();
    j["exo_torque_limit_Nm"] = sys.getConfig().exo.torque_limit;
    j["parameters"] = getModelParameters(sys.getConfig());  // by setModelParameter path, SI
    j["constraint_equations"] = sys.numConstraintEquations();
    j["human_profile"] = describeHumanProfile(sys);
    for (const auto& b : h.bodies) {
        const auto I = boxInertia(b.mass, b.inertia_box);
        j["bodies"].push_back({{"name", b.name}, {"mass_kg", b.mass}, {"com_m", b.p_BCom},
                               {"inertia_kg_m2", {{"xx", I[0]}, {"yy", I[1]}, {"zz", I[2]}}},
                               {"parent", b.parent}});
        nlohmann::json joint{{"name", b.name + "_joint"}, {"type", toString(b.joint)},
                             {"parent", b.parent}, {"child", b.name},
                             {"dof", b.joint == JointType::Free ? 6 : static_cast<int>(b.coordinates.size())}};
        for (const auto& c : b.coordinates)
            joint["coordinates"].push_back({{"name", c.name}, {"axis", c.axis},
                                            {"limits_rad", {c.range_low, c.range_high}},
                                            {"damping_Nms_per_rad", c.damping}});
        j["joints"].push_back(joint);
    }
    return j;
}

}  // namespace exoguard::model
