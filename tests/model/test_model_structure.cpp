// Unit: the kima port's mass, DoF and exo attachment counts; strict model-file parsing.
#define BOOST_TEST_MODULE model_structure
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <array>
#include <regex>

#include "config/input_error.h"
#include "tests/model/test_helpers.h"

using namespace exoguard;
using namespace exoguard::model;

BOOST_AUTO_TEST_CASE(total_mass_and_dof) {
    auto sys = test::makeSystem();
    // kima_human_edited.skel: 76.652 kg in 16 bodies (the paper's ~76.7 kg 50th-percentile male).
    BOOST_CHECK_CLOSE(sys->getHumanMass(), 76.652, 1e-9);
    BOOST_CHECK_EQUAL(sys->numHumanDofs(), 29);
    BOOST_CHECK_EQUAL(sys->getCoordinates().size(), 23u);
    BOOST_CHECK_EQUAL(sys->getMatter().getNumMobilities(), 29);
    BOOST_CHECK_EQUAL(sys->getCoordinates()[0].name, "hip_flexion_l");
    BOOST_CHECK_EQUAL(sys->getCoordinates()[22].name, "elbow_flexion_r");
    BOOST_CHECK_EQUAL(sys->numConstraintEquations(), 0);
}

BOOST_AUTO_TEST_CASE(exo_variants_have_no_redundant_equations) {
    // Sagittal: one point-in-plane per cuff; frontal: point-on-line (2) per cuff. On the weld
    // constraint the frame is a free body (6 mobilities) with 6 more equations; on the rigid mount
    // (the default) it has neither. Either way 29 free DoF remain.
    for (PelvisAnchor anchor : {PelvisAnchor::RigidMount, PelvisAnchor::WeldConstraint}) {
        const int weld = anchor == PelvisAnchor::WeldConstraint ? 6 : 0;
        ModelConfig c = test::withExo(ExoVariant::Sagittal);
        c.exo.anchor = anchor;
        auto sag = test::makeSystem(c);
        BOOST_TEST_INFO("weld equations " << weld);
        BOOST_CHECK_EQUAL(sag->numConstraintEquations(), 2 + weld);
        BOOST_CHECK_CLOSE(sag->getExoMass(), 4.2, 1e-9);
        BOOST_CHECK_EQUAL(sag->numExoActuators(), 2);
        BOOST_CHECK_EQUAL(sag->getMatter().getNumMobilities(), 29 + weld + 2);
        BOOST_CHECK_EQUAL(sag->getMatter().getNumMobilities() - sag->numConstraintEquations(), 29);
        c.exo.variant = ExoVariant::SagittalFrontal;
        auto sf = test::makeSystem(c);
        BOOST_CHECK_EQUAL(sf->numConstraintEquations(), 4 + weld);
        BOOST_CHECK_EQUAL(sf->numExoActuators(), 4);
        BOOST_CHECK_EQUAL(sf->getMatter().getNumMobilities() - sf->numConstraintEquations(), 29);
    }
    BOOST_CHECK(ModelConfig{}.exo.anchor == PelvisAnchor::RigidMount);
}

namespace {
std::string shippedModelText() {
    std::ifstream in(std::string(EXOGUARD_SOURCE_DIR) + "/model/data/kima_human.toml");
    return std::string(std::istreambuf_iterator<char>(in), {});
}
std::string loadError(const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / "exoguard_bad_model.toml";
    std::ofstream(path) << text;
    try {
        loadHumanDescription(path.string());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(bad_model_files_name_field_and_value) {
    const std::string good = shippedModelText();
    std::string neg = std::regex_replace(good, std::regex("mass_kg = 7.6"), "mass_kg = -1.0", std::regex_constants::format_first_only);
    const std::string e1 = loadError(neg);
    BOOST_TEST_INFO(e1);
    BOOST_CHECK(e1.find("mass_kg") != std::string::npos && e1.find("-1") != std::string::npos &&
                e1.find("thigh_l") != std::string::npos && e1.find("(0, 300] kg") != std::string::npos);
    // Finite but not a body: a typo's 1e300 is refused where it is written, not in the simulation.
    for (const auto& [from, to, field] : std::vector<std::array<std::string, 3>>{
             {"mass_kg = 7.6", "mass_kg = 1e300", "mass_kg"},
             {"com_m = \\[0.0, -0.24310125, 0.0\\]", "com_m = [0.0, -1e300, 0.0]", "com_m"},
             {"location_in_parent_m = \\[[^,]*,", "location_in_parent_m = [1e300,", "location_in_parent_m"},
             {"range_rad = \\[0.0, 3.0\\]", "range_rad = [0.0, 1e300]", "range_rad"},
             {"location_m = \\[[^,]*,", "location_m = [1e300,", "location_m"}}) {
        const std::string e = loadError(std::regex_replace(good, std::regex(from), to, std::regex_constants::format_first_only));
        BOOST_TEST_INFO(field << ": " << e);
        BOOST_CHECK(e.find(field) != std::string::npos && e.find("1e+300") != std::string::npos);
    }
    std::string missing = std::regex_replace(good, std::regex("com_m = \\[0.0, -0.24310125, 0.0\\]\n"), "",
                                             std::regex_constants::format_first_only);
    const std::string e2 = loadError(missing);
    BOOST_TEST_INFO(e2);
    BOOST_CHECK(e2.find("missing required field 'com_m'") != std::string::npos);
    const std::string e3 = loadError(good + "\n[[body]]\nname = \"x\"\nparent = \"pelvis\"\njoint = \"weld\"\nwidth = 2\n"
                                           "location_in_parent_m = [0,0,0]\nmass_kg = 1\ncom_m = [0,0,0]\ninertia_box_m = [1,1,1]\n");
    BOOST_TEST_INFO(e3);
    BOOST_CHECK(e3.find("unknown key 'width'") != std::string::npos);
    BOOST_CHECK(loadError(good).empty());
}

namespace {
std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
}
std::string modelConfigError(const std::string& text) {
    const auto p = writeFile(std::filesystem::temp_directory_path() / "exoguard_test_model_config" / "bad.toml", text);
    ModelConfig c;
    try {
        readModelConfigFile(p.string(), c);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

// --model-config (and tune's model_tuned.toml): the [model] table over a base config; everything
// not named keeps the base's value; a relative human_file is read against the file's directory.
BOOST_AUTO_TEST_CASE(model_config_file_sets_named_fields_over_the_base) {
    const auto dir = std::filesystem::temp_directory_path() / "exoguard_test_model_config" / "sub";
    const auto p = writeFile(dir / "m.toml",
                             "[model]\nhuman_file = \"human_tuned.toml\"\n[model.exo]\nvariant = \"sagittal\"\n"
                             "torque_limit = 25\n[model.contact]\nstiffness = 2.5e6\nenabled = true\n"
                             "[model.integrator]\nkind = \"implicit_damping_euler\"\nsubstep = 0.002\n");
    ModelConfig c;
    c.contact.dissipation = 0.7;  // a base value the file does not name
    readModelConfigFile(p.string(), c);
    BOOST_CHECK(c.exo.variant == ExoVariant::Sagittal);
    BOOST_CHECK_EQUAL(c.exo.torque_limit, 25.0);
    BOOST_CHECK_EQUAL(c.contact.stiffness, 2.5e6);
    BOOST_CHECK_EQUAL(c.contact.dissipation, 0.7);
    BOOST_CHECK(c.integrator.kind == IntegratorKind::ImplicitDampingEuler);
    BOOST_CHECK_EQUAL(c.integrator.substep, 0.002);
    BOOST_CHECK_EQUAL(c.human_file, (dir / "human_tuned.toml").lexically_normal().string());
    BOOST_CHECK_EQUAL(getModelParameters(c).at("contact.stiffness"), 2.5e6);
    BOOST_CHECK_EQUAL(getModelParameters(c).size(), 20u);  // every path setModelParameter takes

    // An absolute human_file is kept; a file without human_file keeps the base's.
    ModelConfig d;
    d.human_file = "/elsewhere/base.toml";
    readModelConfigFile(writeFile(dir / "n.toml", "[model.exo]\ntorque_limit = 20\n").string(), d);
    BOOST_CHECK_EQUAL(d.human_file, "/elsewhere/base.toml");
    readModelConfigFile(writeFile(dir / "a.toml", "[model]\nhuman_file = \"/abs/h.toml\"\n").string(), d);
    BOOST_CHECK_EQUAL(d.human_file, "/abs/h.toml");
}

BOOST_AUTO_TEST_CASE(bad_model_config_files_name_file_line_and_key) {
    const std::string unknown = modelConfigError("[model.contact]\nstifness = 1e6\n");
    BOOST_TEST_INFO(unknown);
    BOOST_CHECK(unknown.find("bad.toml:2") != std::string::npos && unknown.find("unknown key 'stifness'") != std::string::npos);
    const std::string range = modelConfigError("[model.contact]\nstiffness = 1e3\n");
    BOOST_TEST_INFO(range);
    BOOST_CHECK(range.find("bad.toml:2") != std::string::npos && range.find("stiffness = 1000") != std::string::npos &&
                range.find("[100000, 1000000000] Pa") != std::string::npos);
    const std::string none = modelConfigError("[contact]\nstiffness = 1e6\n");
    BOOST_TEST_INFO(none);
    BOOST_CHECK(none.find("no [model] table") != std::string::npos);
    const std::string extra = modelConfigError("[model.exo]\ntorque_limit = 20\n[other]\nx = 1\n");
    BOOST_TEST_INFO(extra);
    BOOST_CHECK(extra.find("unknown key 'other'") != std::string::npos);
    const std::string kind = modelConfigError("[model.integrator]\nkind = \"euler\"\n");
    BOOST_TEST_INFO(kind);
    BOOST_CHECK(kind.find("kind = 'euler'") != std::string::npos && kind.find("implicit_damping_euler") != std::string::npos);
    const std::string divisor = modelConfigError("[model.integrator]\nsubstep = 0.0007\n");
    BOOST_TEST_INFO(divisor);
    BOOST_CHECK(divisor.find("divisor") != std::string::npos);
    BOOST_CHECK(modelConfigError("[model.exo]\ntorque_limit = 20\n").empty());
}
