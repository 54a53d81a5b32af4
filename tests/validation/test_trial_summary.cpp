// Unit tests of the multi-trial summary (validation/trial_summary.h): the spread of each check over
// trials, a check missing from a trial counting against it, NaN values left out of the statistics,
// the round trip from a report that runValidation wrote, and errors that name the file and field.
#define BOOST_TEST_MODULE validation_trial_summary
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "input_error_checks.h"
#include "test_paths.h"
#include "validation/errors.h"
#include "validation/report.h"
#include "validation/trial_summary.h"

namespace ev = exoguard::validation;
using exoguard::validation::test::expectInputError;
using exoguard::validation::test::writeTemp;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ev::CheckOutcome outcome(const std::string& name, double value, bool pass) {
  ev::CheckOutcome o;
  o.name = name;
  o.value = value;
  o.pass = pass;
  o.unit = "deg";
  o.comparison = "<=";
  o.threshold = "6";
  return o;
}

// 0.97 against ">= 0.95": passes.
ev::Check passingLowerBoundCheck(const std::string& name) {
  ev::Check c;
  c.name = name;
  c.threshold = "some_threshold";
  c.value = 0.97;
  c.min = 0.95;
  c.unit = "1";
  c.pass = true;
  return c;
}

// A suite that returns the checks it is given, to have runValidation write a real metrics.json.
class FixedSuite : public ev::Suite {
 public:
  explicit FixedSuite(std::vector<ev::Check> checks) : m_checks(std::move(checks)) {}
  std::string getName() const override { return "fixed"; }
  std::string getDescription() const override { return "fixed checks"; }
  ev::SuiteResult run(const ev::Thresholds&) const override {
    ev::SuiteResult r;
    ev::Section s;
    s.id = "fixed";
    s.title = "Fixed";
    s.checks = m_checks;
    r.sections.push_back(s);
    return r;
  }

 private:
  std::vector<ev::Check> m_checks;
};

}  // namespace

BOOST_AUTO_TEST_CASE(spread_over_trials_median_min_max_and_pass_counts) {
  const std::vector<std::vector<ev::CheckOutcome>> trials = {
      {outcome("a", 1.0, true), outcome("b", 10.0, false)},
      {outcome("a", 4.0, true), outcome("b", 2.0, true)},
      {outcome("a", 3.0, true), outcome("b", 7.0, false)},
      {outcome("a", 2.0, true), outcome("b", 1.0, true)}};
  const ev::TrialSummary s = ev::summarizeTrials({"t0", "t1", "t2", "t3"}, trials);
  BOOST_REQUIRE_EQUAL(s.checks.size(), 2u);
  const ev::CheckSpread& a = s.checks[0];
  BOOST_CHECK_EQUAL(a.name, "a");
  BOOST_CHECK_EQUAL(a.trials_evaluated, 4);
  BOOST_CHECK_EQUAL(a.trials_passed, 4);
  BOOST_CHECK_EQUAL(a.min, 1.0);
  BOOST_CHECK_EQUAL(a.max, 4.0);
  BOOST_CHECK_EQUAL(a.median, 2.5);  // even count: the mean of the middle two
  const ev::CheckSpread& b = s.checks[1];
  BOOST_CHECK_EQUAL(b.trials_passed, 2);
  BOOST_CHECK_EQUAL(b.median, 4.5);
  BOOST_CHECK_EQUAL(s.trials_all_passed, 2);  // t1 and t3
  BOOST_CHECK(!s.passed);

  const ev::TrialSummary odd = ev::summarizeTrials({"t0", "t1", "t2"}, {trials[0], trials[1], trials[2]});
  BOOST_CHECK_EQUAL(odd.checks[0].median, 3.0);  // odd count: the middle value
}

BOOST_AUTO_TEST_CASE(every_check_passing_in_every_trial_passes) {
  const ev::TrialSummary s = ev::summarizeTrials(
      {"x", "y"}, {{outcome("a", 1.0, true), outcome("b", 2.0, true)}, {outcome("b", 3.0, true), outcome("a", 0.5, true)}});
  BOOST_CHECK(s.passed);
  BOOST_CHECK_EQUAL(s.trials_all_passed, 2);
  BOOST_CHECK_EQUAL(s.checks[0].name, "a");  // order of first appearance
}

BOOST_AUTO_TEST_CASE(a_check_missing_from_a_trial_counts_against_the_summary) {
  // The second trial fell before enough strides: its report has no "b".
  const ev::TrialSummary s =
      ev::summarizeTrials({"x", "y"}, {{outcome("a", 1.0, true), outcome("b", 2.0, true)}, {outcome("a", 1.5, true)}});
  BOOST_CHECK_EQUAL(s.checks[1].trials_evaluated, 1);
  BOOST_CHECK_EQUAL(s.checks[1].trials_passed, 1);
  BOOST_CHECK_EQUAL(s.trials_all_passed, 2);  // each trial passed what it had
  BOOST_CHECK(!s.passed);                     // but "b" was not shown in every trial
}

BOOST_AUTO_TEST_CASE(nan_values_are_left_out_of_the_statistics) {
  const ev::TrialSummary s = ev::summarizeTrials(
      {"x", "y", "z"}, {{outcome("a", kNaN, false)}, {outcome("a", 5.0, true)}, {outcome("a", 1.0, true)}});
  BOOST_CHECK_EQUAL(s.checks[0].trials_evaluated, 3);
  BOOST_CHECK_EQUAL(s.checks[0].median, 3.0);
  BOOST_CHECK_EQUAL(s.checks[0].min, 1.0);
  const ev::TrialSummary none = ev::summarizeTrials({"x"}, {{outcome("a", kNaN, false)}});
  BOOST_CHECK(std::isnan(none.checks[0].median));
}

BOOST_AUTO_TEST_CASE(bad_trial_lists_are_input_errors) {
  expectInputError([] { ev::summarizeTrials({}, {}); }, {"no trials"});
  expectInputError([] { ev::summarizeTrials({"x", "y"}, {{outcome("a", 1, true)}}); }, {"2 labels", "1 trials"});
  expectInputError([] { ev::summarizeTrials({"x"}, {{outcome("a", 1, true), outcome("a", 2, true)}}); },
                   {"'a'", "twice", "'x'"});
}

BOOST_AUTO_TEST_CASE(reads_back_the_checks_that_run_validation_wrote) {
  const ev::Check lo = passingLowerBoundCheck("fixed.lower");
  ev::Check band = lo;
  band.name = "fixed.band";
  band.value = kNaN;  // could not be computed: written as null, read back as NaN
  band.min = -25.0;
  band.max = 25.0;
  band.unit = "%";
  band.pass = false;
  ev::ValidateOptions o;
  o.out_dir = ev::test::scratchPath("trial_summary_report");
  o.make_figures = false;
  std::ostringstream out, err;
  const int rc = ev::runValidation(o, {std::make_shared<FixedSuite>(std::vector<ev::Check>{lo, band})}, out, err);
  BOOST_CHECK_EQUAL(rc, 1);
  const std::vector<ev::CheckOutcome> got = ev::readCheckOutcomes(o.out_dir / "metrics.json");
  BOOST_REQUIRE_EQUAL(got.size(), 2u);
  BOOST_CHECK_EQUAL(got[0].name, "fixed.lower");
  BOOST_CHECK_EQUAL(got[0].value, 0.97);
  BOOST_CHECK(got[0].pass);
  BOOST_CHECK_EQUAL(got[0].comparison, ">=");
  BOOST_CHECK_EQUAL(got[0].threshold, "0.95");
  BOOST_CHECK_EQUAL(got[1].name, "fixed.band");
  BOOST_CHECK(std::isnan(got[1].value));
  BOOST_CHECK(!got[1].pass);
  BOOST_CHECK_EQUAL(got[1].comparison, "within");
  BOOST_CHECK_EQUAL(got[1].threshold, "[-25, 25]");
  BOOST_CHECK_EQUAL(got[1].unit, "%");
}

BOOST_AUTO_TEST_CASE(writes_json_and_csv_and_leaves_no_temporary_files) {
  const ev::TrialSummary s = ev::summarizeTrials(
      {"phase_00", "phase_50"}, {{outcome("a", 1.0, true)}, {outcome("a", 3.0, false)}});
  const auto dir = ev::test::scratchPath("trial_summary_out");
  std::ostringstream table;
  ev::writeTrialSummary(s, dir, table, {"index.html", "trials/phase_50/index.html"});
  std::ifstream in(dir / "trials_summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  BOOST_CHECK_EQUAL(j["num_trials"].get<int>(), 2);
  BOOST_CHECK_EQUAL(j["trials_all_passed"].get<int>(), 1);
  BOOST_CHECK_EQUAL(j["passed"].get<bool>(), false);
  BOOST_CHECK_EQUAL(j["checks"][0]["median"].get<double>(), 2.0);
  BOOST_CHECK_EQUAL(j["checks"][0]["trials_passed"].get<int>(), 1);
  BOOST_CHECK(std::filesystem::exists(dir / "trials_summary.csv"));
  std::ifstream html(dir / "trials_summary.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  BOOST_CHECK(page.find("<a href=\"trials/phase_50/index.html\">phase_50</a>") != std::string::npos);
  BOOST_CHECK(page.find("1/2") != std::string::npos);
  BOOST_CHECK_THROW(ev::writeTrialSummary(s, dir, table, {"only_one.html"}), ev::InputError);
  BOOST_CHECK(!std::filesystem::exists(dir / "trials_summary.json.tmp"));
  BOOST_CHECK(!std::filesystem::exists(dir / "trials_summary.csv.tmp"));
  BOOST_CHECK(table.str().find("1 of 2 trials passed every check") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_metrics_files_are_input_errors_naming_the_file_and_field) {
  const auto missing = ev::test::scratchPath("no_such_metrics.json");
  expectInputError([&] { ev::readCheckOutcomes(missing); }, {missing.string(), "cannot be read"});
  const auto notJson = writeTemp("not_json.json", "{checks: [");
  expectInputError([&] { ev::readCheckOutcomes(notJson); }, {notJson.string(), "not JSON"});
  const auto noChecks = writeTemp("no_checks.json", "{\"metrics\": []}");
  expectInputError([&] { ev::readCheckOutcomes(noChecks); }, {noChecks.string(), "\"checks\""});
  const auto badPass = writeTemp("bad_pass.json", "{\"checks\": [{\"name\": \"c1\", \"value\": 1, \"pass\": \"yes\"}]}");
  expectInputError([&] { ev::readCheckOutcomes(badPass); }, {badPass.string(), "checks[0]", "c1", "\"pass\""});
  const auto badValue = writeTemp("bad_value.json", "{\"checks\": [{\"name\": \"c2\", \"value\": \"x\", \"pass\": true}]}");
  expectInputError([&] { ev::readCheckOutcomes(badValue); }, {badValue.string(), "c2", "\"value\""});
}

BOOST_AUTO_TEST_CASE(a_baseline_goes_beside_the_checks_and_changes_no_result) {
  // The clip a policy imitates fails a check the policy passes, and lacks another.
  const ev::Check lo = passingLowerBoundCheck("fixed.lower"), other = passingLowerBoundCheck("fixed.other");
  const ev::Baseline clip = ev::makeBaseline("the clip", "reference_clip/index.html",
                                             {outcome("fixed.lower", 0.5, false), outcome("fixed.unused", 1, true)});
  BOOST_CHECK_EQUAL(clip.checks.size(), 2u);
  expectInputError([] { ev::makeBaseline("c", "", {outcome("a", 1, true), outcome("a", 2, true)}); },
                   {"'c'", "'a'", "twice"});

  // The report: exit code and checks as without it; the clip's value beside each check it has.
  ev::ValidateOptions o;
  o.out_dir = ev::test::scratchPath("baseline_report");
  o.make_figures = false;
  o.baseline = clip;
  std::ostringstream out, err;
  const int rc = ev::runValidation(o, {std::make_shared<FixedSuite>(std::vector<ev::Check>{lo, other})}, out, err);
  BOOST_CHECK_EQUAL(rc, 0);
  std::ifstream in(o.out_dir / "metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  BOOST_CHECK_EQUAL(j["passed"].get<bool>(), true);
  BOOST_CHECK_EQUAL(j["baseline_label"].get<std::string>(), "the clip");
  BOOST_CHECK_EQUAL(j["checks"][0]["baseline"]["value"].get<double>(), 0.5);
  BOOST_CHECK_EQUAL(j["checks"][0]["baseline"]["pass"].get<bool>(), false);
  BOOST_CHECK(!j["checks"][1].contains("baseline"));
  std::ifstream html(o.out_dir / "index.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  BOOST_CHECK(page.find("<th><a href=\"reference_clip/index.html\">the clip</a></th>") != std::string::npos);
  BOOST_CHECK(page.find("<td class=\"fail\">0.5 FAIL</td>") != std::string::npos);
  BOOST_CHECK(out.str().find("the clip") != std::string::npos);
  // Its checks read back as without a baseline.
  BOOST_CHECK_EQUAL(ev::readCheckOutcomes(o.out_dir / "metrics.json").size(), 2u);

  // The summary over trials: the same counts; the baseline's value and pass as the last CSV columns.
  ev::TrialSummary s = ev::summarizeTrials({"phase_00", "phase_50"}, {{outcome("fixed.lower", 1.0, true)},
                                                                      {outcome("fixed.lower", 2.0, true)}});
  const bool passed = s.passed;
  s.baseline = clip;
  const auto dir = ev::test::scratchPath("baseline_summary");
  std::ostringstream table;
  ev::writeTrialSummary(s, dir, table);
  BOOST_CHECK(passed);
  std::ifstream js(dir / "trials_summary.json");
  const nlohmann::json sj = nlohmann::json::parse(js);
  BOOST_CHECK_EQUAL(sj["passed"].get<bool>(), true);
  BOOST_CHECK_EQUAL(sj["checks"][0]["baseline"]["value"].get<double>(), 0.5);
  std::ifstream csv(dir / "trials_summary.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  BOOST_CHECK(header.size() > 30 && header.substr(header.size() - 29) == ",baseline_value,baseline_pass");
  BOOST_CHECK(row.size() > 10 && row.substr(row.size() - 10) == ",0.5,false");
  BOOST_CHECK(table.str().find("0.5 FAIL") != std::string::npos);
}
