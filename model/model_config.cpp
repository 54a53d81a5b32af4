#include "model/model_config.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

#include <fmt/format.h>

#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::model {

const char* toString(ExoVariant v) {
    switch (v) {
        case ExoVariant::None: return "none";
        case ExoVariant::Sagittal: return "sagittal";
        case ExoVariant::SagittalFrontal: return "sagittal+frontal";
    }
    return "?";
}

ExoVariant parseExoVariant(const std::string& text, const std::string& what) {
    if (text == "none") return ExoVariant::None;
    if (text == "sagittal") return ExoVariant::Sagittal;
    if (text == "sagittal+frontal") return ExoVariant::SagittalFrontal;
    throw InputError(fmt::format("{} = '{}': expected none, sagittal or sagittal+frontal", what, text));
}

const char* toString(PelvisAnchor a) {
    return a == PelvisAnchor::WeldConstraint ? "weld_constraint" : "rigid_mount";
}

PelvisAnchor parsePelvisAnchor(const std::string& text, const std::string& what) {
    if (text == "weld_constraint") return PelvisAnchor::WeldConstraint;
    if (text == "rigid_mount") return PelvisAnchor::RigidMount;
    throw InputError(fmt::format("{} = '{}': expected weld_constraint or rigid_mount", what, text));
}

int exoActuatorCount(ExoVariant v) {
    return v == ExoVariant::None ? 0 : v == ExoVariant::Sagittal ? 2 : 4;
}

const char* toString(IntegratorKind k) {
    switch (k) {
        case IntegratorKind::SemiExplicitEuler: return "semi_explicit_euler";
        case IntegratorKind::ImplicitDampingEuler: return "implicit_damping_euler";
        case IntegratorKind::RungeKuttaMerson: return "runge_kutta_merson";
        case IntegratorKind::CPodes: return "cpodes";
    }
    return "?";
}

namespace {

struct Param {
    std::function<double&(ModelConfig&)> ref;
    double low, high;
    const char* unit;
};

// Every tunable numeric parameter, by path: one table for reading, setting and validating.
const std::map<std::string, Param>& parameterTable() {
    static const std::map<std::string, Param> table = {
        // 0: the model's own stature (HumanExoSystem::getStature).
        {"human.height", {[](ModelConfig& c) -> double& { return c.human.height; }, 0, 2.5, "m"}},
        {"exo.frame_mass", {[](ModelConfig& c) -> double& { return c.exo.frame_mass; }, 1e-3, 20, "kg"}},
        {"exo.link_mass", {[](ModelConfig& c) -> double& { return c.exo.link_mass; }, 1e-3, 5, "kg"}},
        {"exo.cuff_distance", {[](ModelConfig& c) -> double& { return c.exo.cuff_distance; }, 0.05, 0.4, "m"}},
        {"exo.link_lateral_offset", {[](ModelConfig& c) -> double& { return c.exo.link_lateral_offset; }, 0, 0.2, "m"}},
        {"exo.torque_limit", {[](ModelConfig& c) -> double& { return c.exo.torque_limit; }, 1e-3, 200, "N m"}},
        {"contact.stiffness", {[](ModelConfig& c) -> double& { return c.contact.stiffness; }, 1e5, 1e9, "Pa"}},
        {"contact.dissipation", {[](ModelConfig& c) -> double& { return c.contact.dissipation; }, 0, 10, "s/m"}},
        {"contact.static_friction", {[](ModelConfig& c) -> double& { return c.contact.static_friction; }, 0, 2, ""}},
        {"contact.dynamic_friction", {[](ModelConfig& c) -> double& { return c.contact.dynamic_friction; }, 0, 2, ""}},
        {"contact.viscous_friction", {[](ModelConfig& c) -> double& { return c.contact.viscous_friction; }, 0, 10, "s/m"}},
        {"contact.transition_velocity", {[](ModelConfig& c) -> double& { return c.contact.transition_velocity; }, 1e-4, 1, "m/s"}},
        {"contact.sphere_radius", {[](ModelConfig& c) -> double& { return c.contact.sphere_radius; }, 0.005, 0.1, "m"}},
        {"limits.stiffness", {[](ModelConfig& c) -> double& { return c.limits.stiffness; }, 0, 1e5, "N m/rad"}},
        {"limits.dissipation", {[](ModelConfig& c) -> double& { return c.limits.dissipation; }, 0, 100, "s/rad"}},
        {"integrator.control_interval", {[](ModelConfig& c) -> double& { return c.integrator.control_interval; }, 1e-4, 0.05, "s"}},
        {"integrator.substep", {[](ModelConfig& c) -> double& { return c.integrator.substep; }, 1e-5, 0.05, "s"}},
        {"integrator.accuracy", {[](ModelConfig& c) -> double& { return c.integrator.accuracy; }, 1e-10, 1e-1, ""}},
        {"integrator.constraint_tolerance", {[](ModelConfig& c) -> double& { return c.integrator.constraint_tolerance; }, 1e-12, 1e-2, "m"}},
        {"fall.min_pelvis_height", {[](ModelConfig& c) -> double& { return c.fall.min_pelvis_height; }, 0, 2, "m"}},
    };
    return table;
}

void checkRange(const std::string& path, double v, const Param& p) {
    if (!(v >= p.low && v <= p.high) || !std::isfinite(v))
        throw InputError(fmt::format("model parameter {} = {}: expected a value in [{}, {}] {}", path, v,
                                     p.low, p.high, p.unit));
}

}  // namespace

void setModelParameter(ModelConfig& config, const std::string& path, double value) {
    const auto& table = parameterTable();
    auto it = table.find(path);
    if (it == table.end()) {
        std::string known;
        for (const auto& [k, v] : table) known += (known.empty() ? "" : ", ") + k;
        throw InputError(fmt::format("unknown model parameter '{}': expected one of {}", path, known));
    }
    checkRange(path, value, it->second);
    it->second.ref(config) = value;
}

std::map<std::string, double> getModelParameters(const ModelConfig& config) {
    ModelConfig copy = config;
    std::map<std::string, double> out;
    for (const auto& [path, p] : parameterTable()) out[path] = p.ref(copy);
    return out;
}

void validate(const ModelConfig& config) {
    ModelConfig copy = config;
    for (const auto& [path, p] : parameterTable()) checkRange(path, p.ref(copy), p);
    const double ratio = config.integrator.control_interval / config.integrator.substep;
    const bool fixedStep = config.integrator.kind == IntegratorKind::SemiExplicitEuler ||
                           config.integrator.kind == IntegratorKind::ImplicitDampingEuler;
    if (fixedStep &&
        std::abs(ratio - std::round(ratio)) > 1e-6)
        throw InputError(fmt::format("integrator.substep = {} s: expected a divisor of control_interval = {} s",
                                     config.integrator.substep, config.integrator.control_interval));
}

IntegratorKind parseIntegratorKind(const std::string& text, const std::string& what) {
    for (IntegratorKind k : {IntegratorKind::SemiExplicitEuler, IntegratorKind::ImplicitDampingEuler,
                             IntegratorKind::RungeKuttaMerson, IntegratorKind::CPodes})
        if (text == toString(k)) return k;
    throw InputError(fmt::format("{} = '{}': expected semi_explicit_euler, implicit_damping_euler, runge_kutta_merson or "
                                 "cpodes", what, text));
}

void readModelConfig(StrictTable& t, ModelConfig& c) {
    c.human_file = t.getString("human_file", c.human_file);
    auto readSection = [&](const std::string& section, auto&& extra) {
        auto sub = t.getTable(section);
        if (!sub) return;
        for (const auto& [path, p] : parameterTable()) {
            if (path.rfind(section + ".", 0) != 0) continue;
            const std::string key = path.substr(section.size() + 1);
            if (sub->has(key)) p.ref(c) = sub->requireDoubleIn(key, p.low, p.high, p.unit);
        }
        extra(*sub);
        sub->finish();
    };
    readSection("human", [&](StrictTable& s) {
        if (s.has("profile")) c.human.profile = parseHumanProfile(s.requireString("profile"), s.where("profile"));
        if (s.has("sex")) {
            c.human.sex = s.requireString("sex");
            if (c.human.sex != "male" && c.human.sex != "female")
                throw InputError(fmt::format("{} = '{}': expected male or female", s.where("sex"), c.human.sex));
        }
        if (c.human.height != 0 && c.human.height < 0.5)
            throw InputError(fmt::format("{} = {}: expected 0 (the model's own stature) or a height in [0.5, 2.5] m",
                                         s.where("height"), c.human.height));
    });
    readSection("exo", [&](StrictTable& s) {
        if (s.has("variant")) c.exo.variant = parseExoVariant(s.requireString("variant"), s.where("variant"));
        if (s.has("anchor")) c.exo.anchor = parsePelvisAnchor(s.requireString("anchor"), s.where("anchor"));
    });
    readSection("contact", [&](StrictTable& s) { c.contact.enabled = s.getBool("enabled", c.contact.enabled); });
    readSection("limits", [&](StrictTable& s) {
        c.limits.enabled = s.getBool("enabled", c.limits.enabled);
        c.limits.joint_damping = s.getBool("joint_damping", c.limits.joint_damping);
    });
    readSection("integrator", [&](StrictTable& s) {
        if (!s.has("kind")) return;
        c.integrator.kind = parseIntegratorKind(s.requireString("kind"), s.where("kind"));
    });
    readSection("fall", [&](StrictTable& s) { c.fall.non_foot_contact = s.getBool("non_foot_contact", c.fall.non_foot_contact); });
    validate(c);
}

void readModelConfigFile(const std::string& path, ModelConfig& c) {
    const toml::table root = parseTomlFile(path);
    StrictTable top(root, path, "");
    auto model = top.getTable("model");
    if (!model)
        throw InputError(fmt::format("{}: no [model] table: expected one with any of human_file, [model.human], [model.exo], "
                                     "[model.contact], [model.limits], [model.integrator], [model.fall]", path));
    const std::string before = c.human_file;
    readModelConfig(*model, c);
    model->finish();
    top.finish();
    if (c.human_file != before && !c.human_file.empty() && std::filesystem::path(c.human_file).is_relative())
        c.human_file = (std::filesystem::path(path).parent_path() / c.human_file).lexically_normal().string();
}

}  // namespace exoguard::model
