// Unit tests of `exoguard tune` (validation/tuning.h, issue 10):
// - the whole tuning loop (config file -> parameters by path -> trial -> objective -> Ipopt) recovers a
//   known parameter: the trial is Winter's own gait scaled by thigh_r mass / 7.6 kg, so the objective
//   is zero exactly at 7.6 kg, and Ipopt from 5 kg must land there;
// - a left-leg term compares the left strides (from the left heel strike) with Winter unshifted;
// - the objective is the weighted mean squared curve error in closed form (scale 1.1 on the hip
//   angle: weight * 0.01 * mean(w^2));
// - a config with a misspelt parameter path, or bounds a field does not accept, fails with an
//   InputError naming the file, the field and the path.
// Does not prove: that a simulated objective (clip_tracking) is well posed; the CLI runs that.
#define BOOST_TEST_MODULE identification_tune
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <sstream>

#include "config/input_error.h"
#include "tests/validation/synthetic_gait.h"
#include "tests/validation/test_paths.h"
#include "identification/tuning.h"

using namespace exoguard;
using namespace exoguard::validation;

namespace {
WinterReference winter() {
  return loadWinterReference(getDefaultReferenceDataDir() / "winter1991_normal_cadence.csv");
}
std::filesystem::path writeConfig(const std::string& name, const std::string& text) {
  const auto p = test::scratchPath(name);
  std::ofstream(p) << text;
  return p;
}
const char* kConfig = R"(
trial = "clip_inverse_dynamics"
[solver]
kind = "ipopt"
tolerance = 1e-10
max_iterations = 60
[[parameter]]
path = "human.body.thigh_r.mass_kg"
lower = 3.0
upper = 12.0
start = 5.0
[objective]
[[objective.curve]]
signal = "hip_flexion"
weight = 100.0
[[objective.curve]]
signal = "knee_flexion_moment"
side = "left"
weight = 10.0
)";
}  // namespace

BOOST_AUTO_TEST_CASE(ipopt_recovers_a_known_parameter_through_the_tuning_loop) {
  const auto w = winter();
  const auto human = model::loadHumanDescription(model::defaultHumanDescriptionPath());
  const TuneConfig config = readTuneConfig(writeConfig("tune_ok.toml", kConfig), human);
  BOOST_TEST(config.parameters.size() == 1u);
  BOOST_TEST(config.curves.size() == 2u);
  const TuneModel base{human, {}};
  int builds = 0;
  const TrialBuilder build = [&](const TuneModel& m) {
    ++builds;
    test::SyntheticOptions o;
    o.scale = m.human.bodies[m.human.findBody("thigh_r")].mass / 7.6;
    return test::makeSyntheticWinterTrial(w, o);
  };
  std::ostringstream out;
  const TuneResult r = runTuning(config, base, build, w, out);
  BOOST_TEST(r.start[0] == 5.0);
  BOOST_TEST(r.best[0] == 7.6, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(r.before.objective > 1e-3);
  BOOST_TEST(r.after.objective < 1e-10);
  BOOST_TEST(builds >= r.optimization.evaluations);
  BOOST_TEST(out.str().find("iteration") != std::string::npos, out.str());
}

BOOST_AUTO_TEST_CASE(objective_is_the_weighted_mean_squared_curve_error) {
  const auto w = winter();
  const auto human = model::loadHumanDescription(model::defaultHumanDescriptionPath());
  TuneConfig config = readTuneConfig(writeConfig("tune_obj.toml", kConfig), human);
  config.curves.resize(1);  // hip_flexion, right, weight 100
  test::SyntheticOptions o;
  o.scale = 1.1;
  const auto e = evaluateTuneObjective(config, test::makeSyntheticWinterTrial(w, o), w);
  const Eigen::VectorXd m = w.getCurve("hip_flexion").mean.head(kCyclePoints - 1);
  BOOST_TEST(e.objective == 100.0 * 0.01 * m.squaredNorm() / m.size(), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(e.failed_terms == 0);
}

BOOST_AUTO_TEST_CASE(bad_parameter_path_names_the_field) {
  const auto human = model::loadHumanDescription(model::defaultHumanDescriptionPath());
  std::string text = kConfig;
  text.replace(text.find("human.body.thigh_r.mass_kg"), 26, "model.contact.stifness");
  const auto p = writeConfig("tune_bad.toml", text);
  try {
    readTuneConfig(p, human);
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string m = e.what();
    BOOST_TEST(m.find(p.string()) != std::string::npos, m);
    BOOST_TEST(m.find("path") != std::string::npos, m);
    BOOST_TEST(m.find("model.contact.stifness") != std::string::npos, m);
  }
  text = kConfig;
  text.replace(text.find("human.body.thigh_r.mass_kg"), 26, "human.body.thigh_x.mass_kg");
  BOOST_CHECK_THROW(readTuneConfig(writeConfig("tune_bad2.toml", text), human), InputError);
  text = kConfig;
  text.replace(text.find("lower = 3.0"), 11, "lower = -1.");
  BOOST_CHECK_THROW(readTuneConfig(writeConfig("tune_bad3.toml", text), human), InputError);
}
