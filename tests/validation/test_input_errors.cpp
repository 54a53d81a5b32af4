// Unit tests of input checking: the thresholds file, CSV tables and GaitTrial files are parsed
// strictly and their errors name the file, the line or field, and the value (STYLE.md section 4).
// Also: the GaitTrial CSV form round-trips every signal.
#define BOOST_TEST_MODULE validation_input_errors
#include <boost/test/unit_test.hpp>

#include <algorithm>

#include <fstream>

#include "input_error_checks.h"
#include "test_paths.h"
#include "validation/csv_table.h"
#include "validation/errors.h"
#include "validation/gait_trial.h"
#include "validation/thresholds.h"
#include "validation/winter_reference.h"

namespace ev = exoguard::validation;

namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using exoguard::validation::test::expectInputError;
using exoguard::validation::test::writeTemp;

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  BOOST_TEST_REQUIRE(i != std::string::npos);
  return s.replace(i, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_CASE(shipped_thresholds_parse_and_carry_the_issue_values) {
  const ev::Thresholds t = ev::Thresholds::load(ev::Thresholds::getDefaultPath());
  BOOST_TEST(*t.get("hip_angle_pearson_r").min == 0.95);
  BOOST_TEST(*t.get("hip_angle_rmse_offset_removed").max == 6.0);
  BOOST_TEST(*t.get("knee_angle_pearson_r").min == 0.95);
  BOOST_TEST(*t.get("knee_angle_rmse").max == 10.0);
  BOOST_TEST(*t.get("ankle_angle_pearson_r").min == 0.8);
  BOOST_TEST(*t.get("hip_angle_range_error").min == -25.0);
  BOOST_TEST(*t.get("hip_moment_range_error").max == 25.0);
  BOOST_TEST(*t.get("hip_loop_direction_matches").required == true);
  BOOST_TEST(*t.get("foot_placement_error_wang").max == 4.0);
  for (const auto& s : ev::getThresholdSpecs()) BOOST_TEST(!t.get(s.name).reason.empty());
  const ev::Check c = t.makeCheck("x", "knee_angle_rmse", 10.0, "at the limit");
  BOOST_TEST(c.pass);
  BOOST_TEST(!t.makeCheck("x", "knee_angle_rmse", 10.01, "").pass);
  BOOST_TEST(!t.makeCheck("x", "knee_angle_rmse", std::nan(""), "").pass);
}

BOOST_AUTO_TEST_CASE(bad_thresholds_name_file_line_and_key) {
  const std::string good = readFile(ev::Thresholds::getDefaultPath());
  expectInputError([&] { ev::Thresholds::parse(replaceOnce(good, "max = 6.0\n", "max = 6.0\nmaximum = 7\n"), "th.toml"); },
                   {"th.toml:", "hip_angle_rmse_offset_removed", "unknown key 'maximum'"});
  expectInputError([&] { ev::Thresholds::parse(replaceOnce(good, "unit = \"deg\"", "unit = \"rad\""), "th.toml"); },
                   {"th.toml:", "unit = 'rad'", "expected 'deg'"});
  expectInputError([&] { ev::Thresholds::parse(good + "\n[hip_speed]\nmax = 1\nunit = \"1\"\nreason = \"x\"\n", "th.toml"); },
                   {"th.toml", "unknown threshold [hip_speed]"});
  expectInputError([&] { ev::Thresholds::parse(replaceOnce(good, "[knee_angle_rmse]", "[knee_angle_rmse_x]"), "th.toml"); },
                   {"knee_angle_rmse_x"});
  expectInputError([&] { ev::Thresholds::parse("[min_strides_per_leg\nmin = 1\n", "broken.toml"); },
                   {"broken.toml:1:"});
  // A missing reason.
  const auto i = good.find("[min_strides_per_leg]");
  const auto r = good.find("reason", i);
  const auto e = good.find('\n', r);
  expectInputError([&] { ev::Thresholds::parse(good.substr(0, r) + good.substr(e + 1), "th.toml"); },
                   {"min_strides_per_leg: no reason"});
}

BOOST_AUTO_TEST_CASE(csv_errors_name_file_line_and_column) {
  expectInputError([] { ev::CsvTable::parse("a,b\n1,2\n3,x\n", "t.csv"); }, {"t.csv", "line 3", "column 'b'", "'x'"});
  expectInputError([] { ev::CsvTable::parse("a,b\n1,2,3\n", "t.csv"); }, {"t.csv", "line 2", "3 fields"});
  expectInputError([] { ev::CsvTable::parse("a,a\n1,2\n", "t.csv"); }, {"'a' appears twice"});
  expectInputError([] { ev::CsvTable::parse("a\nnan\n", "t.csv"); }, {"line 2", "not finite"});
  const ev::CsvTable t = ev::CsvTable::parse("# k = v\nx,y\n1,2\n", "t.csv");
  BOOST_TEST(t.getMetadata().at("k") == "v");
  expectInputError([&] { t.getColumn("z"); }, {"t.csv", "no column 'z'", "x, y"});
}

BOOST_AUTO_TEST_CASE(gait_trial_csv_round_trips_and_rejects_bad_files) {
  ev::GaitTrial t;
  t.name = "round trip";
  t.body_mass = 76.65;
  const int n = 5;
  t.time = Eigen::VectorXd::LinSpaced(n, 0.0, 0.04);
  t.q["hip_flexion_r"] = Eigen::VectorXd::LinSpaced(n, 0.1, 0.5);
  t.tau["knee_flexion_l"] = Eigen::VectorXd::LinSpaced(n, -10, 10);
  t.updFoot(ev::Side::Left).F_GFoot = Eigen::Matrix3Xd::Constant(3, n, 300.0);
  t.updFoot(ev::Side::Right).contact = Eigen::VectorXd::Ones(n);
  t.p_GCom = Eigen::Matrix3Xd::Constant(3, n, 0.9);
  t.F_GPush = Eigen::Matrix3Xd::Zero(3, n);
  const auto path = exoguard::validation::test::scratchPath("trial.csv");
  ev::writeGaitTrialCsv(t, path);
  const ev::GaitTrial r = ev::readGaitTrialCsv(path);
  BOOST_TEST(r.name == "round trip");
  BOOST_TEST(r.body_mass == 76.65);
  BOOST_TEST((r.q.at("hip_flexion_r") - t.q.at("hip_flexion_r")).norm() < 1e-9);
  BOOST_TEST((r.tau.at("knee_flexion_l") - t.tau.at("knee_flexion_l")).norm() < 1e-9);
  BOOST_TEST(r.getFoot(ev::Side::Left).F_GFoot(1, 2) == 300.0);
  BOOST_TEST(r.getFoot(ev::Side::Right).contact.size() == n);
  BOOST_TEST(r.p_GCom.cols() == n);
  BOOST_TEST(r.p_GPelvis.cols() == 0);
  const ev::CsvTable raw = ev::CsvTable::read(path);
  for (const char* c : {"time", "hip_flexion_r", "tau_knee_flexion_l", "F_GFoot_l_y", "contact_r", "p_GCom_z", "F_GPush_x"})
    BOOST_TEST(raw.hasColumn(c), "column " << c);

  const std::string text = readFile(path);
  expectInputError([&] { ev::readGaitTrialCsv(writeTemp("a.csv", replaceOnce(text, "hip_flexion_r", "hip_flex_r"))); },
                   {"_a.csv", "column 'hip_flex_r'", "x_"});
  expectInputError([&] { ev::readGaitTrialCsv(writeTemp("b.csv", replaceOnce(text, "p_GCom_z", "x_p_GCom_z"))); },
                   {"_b.csv", "p_GCom", "2 of its 3"});
  expectInputError([&] { ev::readGaitTrialCsv(writeTemp("c.csv", replaceOnce(text, "# body_mass = 76.65", "# body_mass = -3"))); },
                   {"_c.csv", "body_mass", "-3", "> 0 kg"});
  expectInputError([&] { ev::readGaitTrialCsv(writeTemp("d.csv", replaceOnce(text, "# body_mass = 76.65\n", ""))); },
                   {"_d.csv", "body_mass"});
  expectInputError([&] { ev::readGaitTrialCsv(writeTemp("e.csv", replaceOnce(text, "\n0.02,", "\n0.025,"))); },
                   {"_e.csv", "field time", "fixed rate"});
  // A repeated time row is blamed on its own line, not on the first step (the mean step moves).
  const auto row = text.find("\n0.02,");
  const int line = 2 + static_cast<int>(std::count(text.begin(), text.begin() + row, '\n'));
  expectInputError([&] { ev::readGaitTrialCsv(writeTemp("f.csv", replaceOnce(text, "\n0.02,", "\n0.01,"))); },
                   {"_f.csv", "field time", "line " + std::to_string(line) + " (sample 2)", "strictly increasing"});
  // A contact flag that is not 0 or 1.
  ev::GaitTrial bad = t;
  bad.updFoot(ev::Side::Right).contact(3) = 0.5;
  expectInputError([&] { ev::checkGaitTrial(bad, "clip"); }, {"clip", "contact_r", "sample 3", "0.5"});
  bad = t;
  bad.q["hip_flexion_x"] = t.q.at("hip_flexion_r");
  expectInputError([&] { ev::checkGaitTrial(bad, "clip"); }, {"clip", "unknown coordinate 'hip_flexion_x'"});
  expectInputError([] { ev::readGaitTrialCsv("/nonexistent/motion.csv"); }, {"/nonexistent/motion.csv", "cannot open"});
}

BOOST_AUTO_TEST_CASE(winter_table_without_metadata_is_refused) {
  const auto dir = exoguard::validation::test::scratchPath("winter");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(ev::getDefaultReferenceDataDir() / "winter1991_normal_cadence.csv",
                             dir / "winter1991_normal_cadence.csv", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(dir / "winter1991_normal_cadence.meta.json");
  expectInputError([&] { ev::loadWinterReference(dir / "winter1991_normal_cadence.csv"); },
                   {"winter1991_normal_cadence.meta.json", "metadata file is missing"});
  std::filesystem::remove_all(dir);
}
