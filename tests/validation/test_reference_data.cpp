// Validation tests of the shipped reference data (reference_data/):
//  - the Winter (1991) table regenerates byte for byte from reference_data/sources with
//    reference_data/convert.py (python3), and reads back with Winter's published values and signs;
//  - every table has its metadata: citation, sign mapping, the 94 % ankle-moment and variance-floor notes;
//  - the foot-placement model refits from the raw Moore et al. (2015) trial to the shipped numbers,
//    and its lateral gains have the sign Wang & Srinivasan (2014) report (a rightward body deviation
//    in left stance widens the next step).
// Tolerances: the refit is compared to 1e-9 relative (same code, same data; only the JSON's 17-digit
// round trip differs). Does not prove: that the transcriptions match Winter's book (see PROVENANCE.md).
#define BOOST_TEST_MODULE validation_reference_data
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_paths.h"
#include "validation/foot_placement.h"
#include "validation/gait_suites.h"
#include "validation/moore2015.h"
#include "validation/winter_reference.h"

namespace ev = exoguard::validation;
namespace tt = boost::test_tools;

namespace {
const std::filesystem::path kRefDir = ev::getDefaultReferenceDataDir();
const std::filesystem::path kSources = std::filesystem::path(EXOGUARD_SOURCE_DIR) / "reference_data" / "sources";
}  // namespace

BOOST_AUTO_TEST_CASE(winter_table_regenerates_from_the_sources) {
  BOOST_TEST_REQUIRE(std::filesystem::exists(kSources / "winter1991"), "raw sources missing at " << kSources);
  const std::string cmd = "python3 '" + (kRefDir / "convert.py").string() + "' --check --sources '" + kSources.string() +
                          "' --out '" + kRefDir.string() + "'";
  BOOST_TEST(std::system(cmd.c_str()) == 0, cmd);
}

BOOST_AUTO_TEST_CASE(winter_table_reads_back_with_published_values_and_model_signs) {
  const ev::WinterReference w = ev::loadWinterReference(kRefDir / "winter1991_normal_cadence.csv");
  const double d = M_PI / 180;
  BOOST_TEST(w.getCurve("hip_flexion").mean(0) == 19.33 * d, tt::tolerance(1e-12));
  BOOST_TEST(w.getCurve("hip_flexion").mean(1) == 0.5 * (19.33 + 18.92) * d, tt::tolerance(1e-12));  // 1 %: interpolated
  BOOST_TEST(w.getCurve("knee_flexion").mean(72) == 64.86 * d, tt::tolerance(1e-12));
  BOOST_TEST(w.getCurve("ankle_dorsiflexion").mean(66) == -19.77 * d, tt::tolerance(1e-12));
  BOOST_TEST(w.getCurve("hip_flexion").sd(0) == 5.6401 * d, tt::tolerance(1e-12));
  // Moments in the model's signs: Winter's hip extensor +0.600 at 2 % is -0.600 here.
  BOOST_TEST(w.getCurve("hip_flexion_moment").mean(2) == -0.600, tt::tolerance(1e-12));
  BOOST_TEST(w.getCurve("ankle_dorsiflexion_moment").mean(46) == -1.688, tt::tolerance(1e-12));
  BOOST_TEST(w.getCurve("ankle_dorsiflexion_moment").mean(94) == -0.006, tt::tolerance(1e-12));  // flagged, interpolated
  BOOST_TEST(w.getCurve("hip_flexion_moment").sd.size() == 0);
  BOOST_TEST(w.getCurve("grf_y").mean(14) == 10.82, tt::tolerance(1e-12));
  BOOST_TEST(w.toe_off_pct == 64.0);
  BOOST_TEST(w.stride_duration == 1.1396);
  BOOST_TEST(w.citation.find("Winter DA (1991)") != std::string::npos);
  // Variance-floor flags: the horizontal GRF SD is a floor at 0 %, the hip SD never is, the ankle SD
  // at 86 and 88 % is, and so are the interpolated 85, 87 and 89 % next to them.
  BOOST_TEST(w.getCurve("grf_x").sd_is_floor(0) == 1.0);
  BOOST_TEST(w.getCurve("hip_flexion").sd_is_floor.sum() == 0.0);
  BOOST_TEST(w.getCurve("ankle_dorsiflexion").sd_is_floor.sum() == 5.0);
  BOOST_TEST(w.getCurve("ankle_dorsiflexion").sd_is_floor(87) == 1.0);
  BOOST_TEST(w.getCurve("hip_flexion_moment").sd_is_floor.size() == 0);
  const ev::WinterReference l = w.shiftedByHalfCycle();
  BOOST_TEST(l.getCurve("hip_flexion").mean(50) == w.getCurve("hip_flexion").mean(0), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(every_table_has_its_metadata) {
  std::ifstream in(kRefDir / "winter1991_normal_cadence.meta.json");
  nlohmann::json m;
  in >> m;
  BOOST_TEST(m.at("citation").get<std::string>().find("Winter") != std::string::npos);
  for (const char* c : {"hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg", "hip_flexion_moment_Nm_per_kg",
                        "knee_flexion_moment_Nm_per_kg", "ankle_dorsiflexion_moment_Nm_per_kg"}) {
    BOOST_TEST(m.at("sign_mapping").contains(c), c);
    BOOST_TEST(m.at("units").contains(c), c);
  }
  BOOST_TEST(m.at("sign_mapping").at("hip_flexion_moment_Nm_per_kg").at("factor").get<int>() == -1);
  const std::string notes = m.at("notes").dump();
  BOOST_TEST(notes.find("94 %") != std::string::npos);
  BOOST_TEST(notes.find("variance floor") != std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(kRefDir)) {
    if (e.path().extension() != ".csv") continue;
    auto meta = e.path();
    meta.replace_extension(".meta.json");
    BOOST_TEST(std::filesystem::exists(meta), "no metadata for " << e.path());
  }
  std::ifstream fin(kRefDir / "foot_placement_moore2015.json");
  nlohmann::json f;
  fin >> f;
  BOOST_TEST(f.at("metadata").at("doi").get<std::string>() == "10.7717/peerj.918");
  BOOST_TEST(f.at("metadata").at("notes").dump().find("NOT on hand") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(foot_placement_refits_to_the_shipped_model) {
  BOOST_TEST_REQUIRE(std::filesystem::exists(ev::getDefaultMoore2015Dir()), "Moore 2015 data missing");
  const ev::GaitTrial t = ev::readMoore2015Trial(ev::getDefaultMoore2015Dir());
  ev::FootPlacementOptions o;
  o.leg_length = ev::calcMeanBodyPointHeight(t, o.body_point);
  const auto steps = ev::extractSteps(t, o);
  const ev::FootPlacementModel fit = ev::fitFootPlacement(steps, o.leg_length, o);
  const ev::FootPlacementModel shipped = ev::readFootPlacementModelJson(kRefDir / "foot_placement_moore2015.json");
  BOOST_TEST(fit.leg_length == shipped.leg_length, tt::tolerance(1e-12));
  for (ev::Side s : ev::kSides) {
    const ev::StanceFit& a = fit.getStance(s);
    const ev::StanceFit& b = shipped.getStance(s);
    for (int k = 0; k < 4; ++k) {
      BOOST_TEST(a.lateral.gains(k) == b.lateral.gains(k), tt::tolerance(1e-9));
      BOOST_TEST(a.fore_aft.gains(k) == b.fore_aft.gains(k), tt::tolerance(1e-9));
    }
    BOOST_TEST(a.lateral.r_squared == b.lateral.r_squared, tt::tolerance(1e-9));
    BOOST_TEST(a.lateral.n == b.lateral.n);
    BOOST_TEST(a.hof.offset.y() == b.hof.offset.y(), tt::tolerance(1e-9));
    // About 43 steps per stance leg in 60 s; the lateral model explains most of the variance (Wang: > 80 %
    // with more predictors and phases) and a rightward (+z) COM deviation moves the next foot right (+z).
    BOOST_TEST(a.lateral.n > 35);
    BOOST_TEST(a.lateral.r_squared > 0.6);
    BOOST_TEST(a.lateral.gains(1) > 0.5);
    BOOST_TEST(a.lateral.residual_sd < 0.015);
  }
  // Step width: the right foot lands to the right of the left one and vice versa.
  BOOST_TEST(fit.getStance(ev::Side::Left).lateral.mean_output > 0.1);
  BOOST_TEST(fit.getStance(ev::Side::Right).lateral.mean_output < -0.1);
}

BOOST_AUTO_TEST_CASE(moore_trial_through_the_suites_reproduces_the_fit_residuals) {
  // Validating the Moore trial itself: both legs have their ~44 strides, and predicting every step
  // from the trial's own mean step with the model fitted on it leaves exactly the fit's residuals:
  // RMS^2 = sum over stance legs of (N - 5)(sd_x^2 + sd_z^2) / N_total.
  BOOST_TEST_REQUIRE(std::filesystem::exists(ev::getDefaultMoore2015Dir()), "Moore 2015 data missing");
  auto trial = std::make_shared<const ev::GaitTrial>(ev::readMoore2015Trial(ev::getDefaultMoore2015Dir()));
  auto refs = std::make_shared<const ev::ReferenceSet>(ev::loadReferenceSet());
  ev::ValidateOptions o;
  o.out_dir = exoguard::validation::test::scratchPath("report_moore");
  o.make_figures = false;
  o.suites = {"gait_cycle", "foot_placement"};
  std::ostringstream out, err;
  BOOST_TEST(ev::runValidation(o, ev::makeGaitSuites(trial, refs), out, err) == 0, out.str() << err.str());
  std::ifstream in(o.out_dir / "metrics.json");
  nlohmann::json j;
  in >> j;
  std::map<std::string, double> v;
  for (const auto& c : j.at("checks")) v[c.at("name").get<std::string>()] = c.at("value").get<double>();
  for (const auto& m : j.at("metrics")) v[m.at("name").get<std::string>()] = m.at("value").get<double>();
  BOOST_TEST(v.at("gait_cycle.left.strides") >= 40.0);
  BOOST_TEST(v.at("gait_cycle.right.strides") >= 40.0);
  BOOST_TEST(v.at("gait_cycle.right.stride_duration") == 1.33, tt::tolerance(0.05));  // event file: ~1.3 s
  double ss = 0, n = 0;
  for (ev::Side s : ev::kSides) {
    const ev::StanceFit& f = refs->foot_placement.getStance(s);
    ss += (f.lateral.n - 5) * (std::pow(f.lateral.residual_sd, 2) + std::pow(f.fore_aft.residual_sd, 2));
    n += f.lateral.n;
  }
  BOOST_TEST(v.at("foot_placement.all_steps_wang_rms_error") == 100 * std::sqrt(ss / n), tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(a_healthy_adult_passes_the_hip_and_knee_checks) {
  // Property of the thresholds: one healthy adult's treadmill walking (Moore et al. 2015, 0.8 m/s,
  // slower than Winter's 1.33 m/s) passes every hip- and knee-angle check on both legs, so those
  // thresholds are not stricter than human variation. Not asserted, and reported to review: this
  // slow trial fails ankle r >= 0.8 (r ~ 0.5-0.66: later toe-off at 66 % stance) and, on the left,
  // the hip moment range (-32 %).
  auto trial = std::make_shared<const ev::GaitTrial>(ev::readMoore2015Trial(ev::getDefaultMoore2015Dir()));
  auto refs = std::make_shared<const ev::ReferenceSet>(ev::loadReferenceSet());
  ev::ValidateOptions o;
  o.out_dir = exoguard::validation::test::scratchPath("report_moore_angles");
  o.make_figures = false;
  o.suites = {"joint_angles"};
  std::ostringstream out, err;
  ev::runValidation(o, ev::makeGaitSuites(trial, refs), out, err);
  std::ifstream in(o.out_dir / "metrics.json");
  nlohmann::json j;
  in >> j;
  int n = 0;
  for (const auto& c : j.at("checks")) {
    const std::string name = c.at("name").get<std::string>();
    if (name.find(".hip_") == std::string::npos && name.find(".knee_") == std::string::npos) continue;
    ++n;
    BOOST_TEST(c.at("pass").get<bool>(), name << " = " << c.at("value"));
  }
  BOOST_TEST(n == 10);  // (3 hip + 2 knee) x 2 legs
}
