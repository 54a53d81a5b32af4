// Validation tests of the gait suites against Winter (1991), normal cadence
// (reference_data/winter1991_normal_cadence.csv, Winter DA, The Biomechanics and Motor Control of
// Human Gait, 2nd ed., 1991):
//  - a synthetic stride made from Winter's own curves passes every check with zero error;
//  - the same curves shifted by 10 % of the cycle fail exactly the shape checks (r, RMSE), and scaled
//    by 1.5 fail exactly the range and knee-RMSE checks; the rest still pass;
//  - the report has its files, and gait_cycle.csv its columns, found by name;
//  - exit codes 0 / 1 / 2.
// Tolerances: "zero error" is 1e-9 (rounding of the resampling only). The expected failing sets
// follow from the thresholds in validation/thresholds.toml: a 10 % shift gives hip r 0.78, knee r 0.56,
// ankle r 0.44, hip RMSE 7.7 deg, knee RMSE 18 deg; a 1.5 scale gives ranges +50 %, knee RMSE 15.7 deg,
// hip offset-removed RMSE 5.8 deg (< 6: passes).
// Does not prove: that a simulated walker matches Winter (that is what `exoguard validate` reports).
#define BOOST_TEST_MODULE validation_winter_suites
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "synthetic_gait.h"
#include "test_paths.h"
#include "validation/csv_table.h"
#include "validation/gait_suites.h"

namespace ev = exoguard::validation;

namespace {

struct Run {
  int exit_code = -1;
  std::map<std::string, bool> pass;
  std::map<std::string, double> value;
  std::map<std::string, double> metric;
  nlohmann::json metrics_json;
  std::filesystem::path dir;
  std::string out, err;
};

Run runSuites(const ev::GaitTrial& trial, const std::string& tag, std::vector<std::string> suites = {},
              bool figures = false) {
  auto refs = std::make_shared<const ev::ReferenceSet>(ev::loadReferenceSet());
  ev::ValidateOptions o;
  o.out_dir = exoguard::validation::test::scratchPath("report_" + tag);
  std::filesystem::remove_all(o.out_dir);
  o.make_figures = figures;
  o.suites = std::move(suites);
  o.motion = tag;
  std::ostringstream out, err;
  Run r;
  r.exit_code = ev::runValidation(o, ev::makeGaitSuites(std::make_shared<const ev::GaitTrial>(trial), refs), out, err);
  r.out = out.str();
  r.err = err.str();
  r.dir = o.out_dir;
  if (r.exit_code == 2) return r;
  std::ifstream in(o.out_dir / "metrics.json");
  in >> r.metrics_json;
  for (const auto& c : r.metrics_json.at("checks")) {
    r.pass[c.at("name").get<std::string>()] = c.at("pass").get<bool>();
    r.value[c.at("name").get<std::string>()] = c.at("value").is_null() ? NAN : c.at("value").get<double>();
  }
  for (const auto& m : r.metrics_json.at("metrics"))
    r.metric[m.at("name").get<std::string>()] = m.at("value").is_null() ? NAN : m.at("value").get<double>();
  return r;
}

std::set<std::string> failed(const Run& r) {
  std::set<std::string> f;
  for (const auto& [n, p] : r.pass)
    if (!p) f.insert(n);
  return f;
}

std::set<std::string> bothLegs(const std::vector<std::string>& names) {
  std::set<std::string> s;
  for (const auto& n : names) {
    const auto i = n.find("{}");
    s.insert(n.substr(0, i) + "left" + n.substr(i + 2));
    s.insert(n.substr(0, i) + "right" + n.substr(i + 2));
  }
  return s;
}

const ev::WinterReference& winter() {
  static const ev::WinterReference w = ev::loadWinterReference(ev::getDefaultReferenceDataDir() / "winter1991_normal_cadence.csv");
  return w;
}

}  // namespace

BOOST_AUTO_TEST_CASE(synthetic_winter_stride_passes_every_check_with_zero_error) {
  const Run r = runSuites(ev::test::makeSyntheticWinterTrial(winter()), "winter", {}, true);
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  std::set<std::string> expected = bothLegs(
      {"gait_cycle.{}.strides", "joint_angles.{}.hip_pearson_r", "joint_angles.{}.hip_rmse_offset_removed",
       "joint_angles.{}.hip_range_error", "joint_angles.{}.knee_pearson_r", "joint_angles.{}.knee_rmse",
       "joint_angles.{}.ankle_pearson_r", "hip_loop.{}.moment_range_error", "hip_loop.{}.direction_matches"});
  expected.insert("gait_cycle.step_time_asymmetry");  // the synthetic trial has no ground forces
  std::set<std::string> names;
  for (const auto& [n, p] : r.pass) names.insert(n);
  BOOST_TEST(names == expected);
  BOOST_TEST(failed(r).empty());
  for (const char* leg : {"left", "right"}) {
    const std::string p = std::string("joint_angles.") + leg + ".";
    for (const char* j : {"hip", "knee", "ankle"}) {
      BOOST_TEST(r.metric.at(p + j + "_rmse") < 1e-9);
      BOOST_TEST(r.metric.at(p + j + "_pearson_r") == 1.0, boost::test_tools::tolerance(1e-12));
      BOOST_TEST(r.metric.at(p + j + "_within_1sd") == 100.0);
      BOOST_TEST(r.metric.at(p + j + "_peak_max_lag") == 0.0);
    }
    BOOST_TEST(std::abs(r.value.at(p + "hip_range_error")) < 1e-9);
    BOOST_TEST(std::abs(r.value.at(std::string("hip_loop.") + leg + ".moment_range_error")) < 1e-9);
    BOOST_TEST(r.metric.at(std::string("hip_loop.") + leg + ".net_work") == r.metric.at("hip_loop.winter.net_work"),
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.metric.at(std::string("joint_moments.") + leg + ".ankle_rmse") < 1e-9);
    BOOST_TEST(r.metric.at(std::string("gait_cycle.") + leg + ".stance") == 63.0, boost::test_tools::tolerance(1e-9));
  }
  BOOST_TEST(r.value.at("gait_cycle.right.strides") == 4.0);
  BOOST_TEST(r.value.at("gait_cycle.left.strides") == 3.0);
  // The report: files, figures (gnuplot), summary, skipped foot placement (no COM, no push).
  for (const char* f : {"index.html", "metrics.json", "curves/gait_cycle.csv", "figures/angle_hip.png",
                        "figures/angle_hip.svg", "figures/angle_knee.svg", "figures/angle_ankle.png",
                        "figures/hip_loop.png", "figures/hip_loop.svg", "figures/moment_ankle.svg"})
    BOOST_TEST(std::filesystem::exists(r.dir / f), f);
  BOOST_TEST(r.out.find("PASS: 19 of 19 checks passed") != std::string::npos, r.out);
  BOOST_TEST(r.value.at("gait_cycle.step_time_asymmetry") < 1e-9);
  std::ifstream html(r.dir / "index.html");
  std::stringstream hs;
  hs << html.rdbuf();
  BOOST_TEST(hs.str().find("Winter DA (1991)") != std::string::npos);
  BOOST_TEST(hs.str().find("figures/hip_loop.svg") != std::string::npos);
  BOOST_TEST(hs.str().find("Foot placement after a push") != std::string::npos);
  BOOST_TEST(!r.metrics_json.at("skipped").empty());
}

BOOST_AUTO_TEST_CASE(gait_cycle_csv_has_winter_signs_and_named_columns) {
  const Run r = runSuites(ev::test::makeSyntheticWinterTrial(winter()), "winter_csv", {"gait_cycle"});
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.out << r.err);
  const ev::CsvTable t = ev::CsvTable::read(r.dir / "curves/gait_cycle.csv");
  BOOST_TEST(t.getNumRows() == 101u);
  const std::vector<std::string> names{"pct", "hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg",
                                       "hip_moment_Nm_per_kg", "knee_moment_Nm_per_kg", "ankle_moment_Nm_per_kg"};
  for (std::size_t j = 1; j < names.size(); ++j) BOOST_TEST(t.hasColumn(names[j] + "_sd"), names[j] + "_sd");
  // Against the raw table, in Winter's signs: hip at 0 % is 19.33 deg, hip moment at 2 % is +0.600
  // (extensor), ankle moment at 46 % is +1.688 (plantarflexor), knee at 72 % is 64.86 deg.
  BOOST_TEST(t.getColumn("pct")[4] == 4.0);
  BOOST_TEST(t.getColumn("hip_flexion_deg")[0] == 19.33, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(t.getColumn("hip_moment_Nm_per_kg")[2] == 0.600, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(t.getColumn("ankle_moment_Nm_per_kg")[46] == 1.688, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(t.getColumn("knee_flexion_deg")[72] == 64.86, boost::test_tools::tolerance(1e-9));
  // The 94 % ankle moment is the interpolated one: (0.001 + 0.011) / 2 = 0.006 plantarflexor.
  BOOST_TEST(t.getColumn("ankle_moment_Nm_per_kg")[94] == 0.006, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(t.getColumn("hip_flexion_deg_sd")[10] < 1e-9);  // identical strides
  BOOST_TEST(r.pass.size() == 3u);  // only the gait_cycle suite ran: strides of each leg, step times
}

BOOST_AUTO_TEST_CASE(curves_shifted_by_ten_percent_fail_the_shape_checks) {
  ev::test::SyntheticOptions o;
  o.shift_pct = 10;
  const Run r = runSuites(ev::test::makeSyntheticWinterTrial(winter(), o), "shift");
  BOOST_TEST(r.exit_code == 1);
  const std::set<std::string> expected = bothLegs({"joint_angles.{}.hip_pearson_r", "joint_angles.{}.hip_rmse_offset_removed",
                                                  "joint_angles.{}.knee_pearson_r", "joint_angles.{}.knee_rmse",
                                                  "joint_angles.{}.ankle_pearson_r"});
  BOOST_TEST(failed(r) == expected);
  BOOST_TEST(r.value.at("joint_angles.right.hip_pearson_r") == 0.780, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(r.metric.at("joint_angles.right.hip_peak_max_lag") == 10.0);
  BOOST_TEST(r.out.find("FAIL") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(curves_scaled_by_one_and_a_half_fail_the_range_checks) {
  ev::test::SyntheticOptions o;
  o.scale = 1.5;
  const Run r = runSuites(ev::test::makeSyntheticWinterTrial(winter(), o), "scale");
  BOOST_TEST(r.exit_code == 1);
  const std::set<std::string> expected =
      bothLegs({"joint_angles.{}.hip_range_error", "joint_angles.{}.knee_rmse", "hip_loop.{}.moment_range_error"});
  BOOST_TEST(failed(r) == expected);
  BOOST_TEST(r.value.at("joint_angles.left.hip_range_error") == 50.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.value.at("hip_loop.left.moment_range_error") == 50.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.metric.at("hip_loop.right.net_work") == 2.25 * r.metric.at("hip_loop.winter.net_work"),
             boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(reversed_hip_moment_fails_the_direction_check) {
  ev::GaitTrial t = ev::test::makeSyntheticWinterTrial(winter());
  for (const char* c : {"hip_flexion_l", "hip_flexion_r"}) t.tau[c] = -t.tau[c];
  const Run r = runSuites(t, "reversed", {"hip_loop"});
  BOOST_TEST(r.exit_code == 1);
  BOOST_TEST(failed(r) == bothLegs({"hip_loop.{}.direction_matches"}));
}

BOOST_AUTO_TEST_CASE(no_strides_fail_and_bad_input_exits_two) {
  ev::GaitTrial t = ev::test::makeSyntheticWinterTrial(winter());
  t.updFoot(ev::Side::Left).contact.setOnes();  // never lifts the foot
  const Run r = runSuites(t, "no_strides", {"gait_cycle", "joint_angles"});
  BOOST_TEST(r.exit_code == 1);
  BOOST_TEST(!r.pass.at("gait_cycle.left.strides"));
  BOOST_TEST(r.pass.count("joint_angles.left.hip_pearson_r") == 0u);  // skipped, with a reason
  BOOST_TEST(r.pass.at("joint_angles.right.hip_pearson_r"));

  const Run bad_suite = runSuites(ev::test::makeSyntheticWinterTrial(winter()), "bad_suite", {"stability"});
  BOOST_TEST(bad_suite.exit_code == 2);
  BOOST_TEST(bad_suite.err.find("--suite stability") != std::string::npos, bad_suite.err);
  BOOST_TEST(bad_suite.err.find("joint_angles") != std::string::npos);

  std::ostringstream out, err;
  BOOST_TEST(ev::validateMotionFile("/nonexistent/motion.csv", {}, out, err) == 2);
  BOOST_TEST(err.str().find("/nonexistent/motion.csv") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(motion_file_round_trip_validates_the_same) {
  const auto path = exoguard::validation::test::scratchPath("winter_motion.csv");
  ev::writeGaitTrialCsv(ev::test::makeSyntheticWinterTrial(winter()), path);
  ev::ValidateOptions o;
  o.out_dir = exoguard::validation::test::scratchPath("report_file");
  o.make_figures = false;
  std::ostringstream out, err;
  BOOST_TEST(ev::validateMotionFile(path, o, out, err) == 0, out.str() << err.str());
  std::filesystem::remove(path);
}

BOOST_AUTO_TEST_CASE(no_figures_is_said_once_per_run_not_once_per_figure) {
  auto refs = std::make_shared<const ev::ReferenceSet>(ev::loadReferenceSet());
  ev::ValidateOptions o;
  o.out_dir = exoguard::validation::test::scratchPath("report_nofigures");
  o.make_figures = false;
  o.suites = {"joint_angles", "hip_loop"};  // four figures
  std::ostringstream out, err;
  const auto trial = std::make_shared<const ev::GaitTrial>(ev::test::makeSyntheticWinterTrial(winter()));
  BOOST_TEST(ev::runValidation(o, ev::makeGaitSuites(trial, refs), out, err) == 0);
  const std::string e = err.str();
  const auto first = e.find("figures disabled");
  BOOST_TEST_REQUIRE(first != std::string::npos, e);
  BOOST_TEST(e.find("figures disabled", first + 1) == std::string::npos, e);
}

BOOST_AUTO_TEST_CASE(a_missing_gnuplot_is_reported_not_fatal) {
  auto refs = std::make_shared<const ev::ReferenceSet>(ev::loadReferenceSet());
  ev::ValidateOptions o;
  o.out_dir = exoguard::validation::test::scratchPath("report_nognuplot");
  std::filesystem::remove_all(o.out_dir);
  o.gnuplot = "/nonexistent/gnuplot";
  o.suites = {"hip_loop"};
  std::ostringstream out, err;
  const auto trial = std::make_shared<const ev::GaitTrial>(ev::test::makeSyntheticWinterTrial(winter()));
  BOOST_TEST(ev::runValidation(o, ev::makeGaitSuites(trial, refs), out, err) == 0);
  BOOST_TEST(err.str().find("gnuplot failed") != std::string::npos, err.str());
  std::ifstream html(o.out_dir / "index.html");
  std::stringstream hs;
  hs << html.rdbuf();
  BOOST_TEST(hs.str().find("Figure not drawn") != std::string::npos);
  BOOST_TEST(std::filesystem::exists(o.out_dir / "figures/hip_loop.gp"));  // the script stays for redrawing
  BOOST_TEST(!std::filesystem::exists(o.out_dir / "figures/hip_loop.png"));
}

BOOST_AUTO_TEST_CASE(same_motion_gives_the_same_metrics_bit_for_bit) {
  const ev::GaitTrial t = ev::test::makeSyntheticWinterTrial(winter(), {7.0, 1.2});
  const Run a = runSuites(t, "det_a");
  const Run b = runSuites(t, "det_b");
  BOOST_TEST(a.exit_code == b.exit_code);
  nlohmann::json ja = a.metrics_json, jb = b.metrics_json;
  ja.erase("motion");
  jb.erase("motion");
  BOOST_TEST(ja.dump() == jb.dump());
}
