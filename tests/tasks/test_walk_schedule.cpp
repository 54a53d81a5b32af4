// Unit tests of the walking config's [schedule] (tasks/walk/walk_schedule.h) and of how a trained
// walker is read back (tasks/walk/walking_policy.h): the policy acts with the servo gains and pose
// kernel its schedule had at the iteration the policy was written, not with [env]'s start values.
#define BOOST_TEST_MODULE tasks_walk_schedule
#include <boost/test/unit_test.hpp>

#include <limits>
#include <string>

#include "config/input_error.h"
#include "rl/gaussian_policy.h"
#include "rl/policy_export.h"
#include "tasks/walk/walk_schedule.h"
#include "tasks/walk/walking_policy.h"
#include "tests/scratch_dir.h"

using namespace exoguard;
using namespace exoguard::learning;

namespace {

const char* kScheduledConfig = R"([env]
human_profile = "young"
k_q = 2.0

[schedule.pd_gain_scale]
hip_flexion_l = [[0, 1.0], [300, 1.0], [1500, 0.125]]

[schedule]
k_q = [[0, 2.0], [1500, 2.0], [2000, 8.0]]
w_grf = [[0, 0.0], [2000, 0.0], [2400, 1.0]]
)";

double gainScale(const WalkTaskConfig& c, const std::string& name) {
    for (const auto& [n, v] : c.pd_gain_scale)
        if (n == name) return v;
    return std::numeric_limits<double>::quiet_NaN();
}

/// A 53 -> 4 -> 24 walker of zeros written as `iteration`'s export (-1: none).
void writeWalker(const test::ScratchDir& dir, long long iteration) {
    GaussianPolicy<float> p(kWalkObservationSize, {4}, kWalkActionSize + 1, 0.0f);
    writeExportedPolicy(p, nullptr, dir.path() / "policy.exgp", iteration);
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_scheduled_value_is_piecewise_linear_and_constant_outside_its_points) {
    ScheduledValue v;
    v.points = {{300, 1.0}, {1500, 0.125}};
    BOOST_TEST(v.at(0) == 1.0);
    BOOST_TEST(v.at(300) == 1.0);
    BOOST_TEST(v.at(900) == 0.5625, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(v.at(1500) == 0.125);
    BOOST_TEST(v.at(1000000) == 0.125);
}

BOOST_AUTO_TEST_CASE(the_schedule_ends_at_its_latest_point_over_all_series) {
    test::ScratchDir dir("schedule_end");
    const WalkSchedule s = loadWalkSchedule(dir.write("c.toml", kScheduledConfig).string());
    BOOST_TEST(s.endIteration() == 2400);
    BOOST_TEST(WalkSchedule{}.endIteration() == 0);
    const WalkTaskConfig at = s.apply(WalkTaskConfig{}, 1750);
    BOOST_TEST(at.k_q == 5.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(gainScale(at, "hip_flexion_l") == 0.125);
    BOOST_TEST(s.apply(WalkTaskConfig{}, 2200).w_grf == 0.5, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(the_torque_penalty_and_the_fastest_clock_are_scheduled_too) {
    test::ScratchDir dir("schedule_tau_rate");
    const WalkSchedule s = loadWalkSchedule(dir.write("c.toml", R"([schedule]
w_tau = [[0, 0.005], [2700, 0.005], [3300, 0.05]]
phase_rate_max = [[0, 1.4], [2700, 1.4], [3300, 1.2]]
w_rate = [[0, 0.0], [2950, 0.0], [3300, 5.0]]
)").string());
    BOOST_TEST(s.endIteration() == 3300);
    BOOST_TEST(s.allSeries().size() == 6u);
    const WalkTaskConfig before = s.apply(WalkTaskConfig{}, 2000), mid = s.apply(WalkTaskConfig{}, 3000);
    BOOST_TEST(before.w_tau == 0.005);
    BOOST_TEST(before.phase_rate_max == 1.4);
    BOOST_TEST(mid.w_tau == 0.0275, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(mid.phase_rate_max == 1.3, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(s.apply(WalkTaskConfig{}, 9000).phase_rate_max == 1.2);
    BOOST_TEST(before.w_rate == 0.0);
    BOOST_TEST(s.apply(WalkTaskConfig{}, 3300).w_rate == 5.0);
    BOOST_TEST(!s.empty());
    BOOST_TEST(WalkSchedule{}.empty());
}

BOOST_AUTO_TEST_CASE(bad_schedules_name_file_key_and_expected_form) {
    test::ScratchDir dir("schedule_bad");
    const auto expectError = [&](const std::string& text, const std::string& part) {
        const std::string path = dir.write("bad.toml", text).string();
        BOOST_CHECK_EXCEPTION(loadWalkSchedule(path), InputError, [&](const InputError& e) {
            const std::string what = e.what();
            BOOST_TEST_INFO(what);
            return test::contains(what, "bad.toml") && test::contains(what, part);
        });
    };
    expectError("[schedule]\nk_q = [[0, 2.0], [0, 3.0]]\n", "iterations increasing");
    expectError("[schedule]\nk_q = [[-5, 2.0]]\n", "k_q");
    expectError("[schedule]\ntarget_lead = [[0, 0.5]]\n", "[0, 0.2] s");
    expectError("[schedule]\nk_q = 3.0\n", "[[iteration, value], ...]");
    expectError("[schedule]\nk_qq = [[0, 2.0]]\n", "k_qq");
    expectError("[schedule]\nw_grf = [[0, 200.0]]\n", "w_grf");
    expectError("[schedule]\nw_tau = [[0, -1.0]]\n", "w_tau");
    expectError("[schedule]\nphase_rate_max = [[0, 0.9]]\n", "[1, 3]");
    expectError("[schedule.pd_gain_scale]\nhip_flexion_l = [[0, 20.0]]\n", "hip_flexion_l");
}

BOOST_AUTO_TEST_CASE(a_trained_walker_acts_with_the_schedule_of_the_iteration_it_was_written_at) {
    test::ScratchDir dir("walker_schedule");
    dir.write("train_config.toml", kScheduledConfig);
    writeWalker(dir, 900);
    const WalkerPolicy w = loadWalkerPolicy(dir.path().string());
    BOOST_TEST(w.policy.getTrainingIteration() == 900);
    BOOST_TEST(w.schedule_iteration == 900);
    BOOST_TEST(gainScale(w.task, "hip_flexion_l") == 0.5625, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(w.task.k_q == 2.0);
    BOOST_TEST((w.task.human_profile == model::HumanProfile::Young));
}

BOOST_AUTO_TEST_CASE(a_walker_that_does_not_say_its_iteration_is_read_at_the_schedule_end) {
    test::ScratchDir dir("walker_schedule_end");
    dir.write("train_config.toml", kScheduledConfig);
    writeWalker(dir, -1);
    const WalkerPolicy w = loadWalkerPolicy(dir.path().string());
    BOOST_TEST(w.schedule_iteration == 2400);
    BOOST_TEST(w.task.w_grf == 1.0);
    BOOST_TEST(gainScale(w.task, "hip_flexion_l") == 0.125);
    BOOST_TEST(w.task.k_q == 8.0);
}

BOOST_AUTO_TEST_CASE(a_walker_without_a_schedule_keeps_its_env) {
    test::ScratchDir dir("walker_no_schedule");
    dir.write("train_config.toml", "[env]\nk_q = 3.0\n");
    writeWalker(dir, 77);
    const WalkerPolicy w = loadWalkerPolicy(dir.path().string());
    BOOST_TEST(w.schedule_iteration == -1);
    BOOST_TEST(w.task.k_q == 3.0);
    BOOST_TEST((w.task.human_profile == model::HumanProfile::Paper));  // a config without the key predates profiles
}
