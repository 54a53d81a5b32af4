// PushBoundary: a stability region's boundary as a push distribution (interpolation, wrap at
// +-180 deg, strict reading of the region's JSON) and its use in the recovery task's [env].
#define BOOST_TEST_MODULE tasks_push_boundary
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "tasks/recovery/push_boundary.h"
#include "tasks/recovery/recovery_task.h"
#include "config/input_error.h"
#include "tests/scratch_dir.h"

using namespace exoguard;
using namespace exoguard::learning;

namespace {
double rad(double deg) { return deg * M_PI / 180.0; }
bool says(const InputError& e, std::initializer_list<const char*> parts) {
    for (const char* p : parts)
        if (!test::contains(e.what(), p)) return false;
    return true;
}
}  // namespace

BOOST_AUTO_TEST_CASE(interpolates_between_directions_and_wraps_through_180) {
    // Four points 90 deg apart, not symmetric, starting at -180.
    const PushBoundary b({-180, -90, 0, 90}, {400, 800, 1200, 1000}, "test");
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(-180)), 400, 1e-12);
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(0)), 1200, 1e-12);
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(-45)), 1000, 1e-12);
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(30)), 1200 - 200.0 / 3, 1e-12);
    // 90..180 runs from the last point (1000) to the first (400) at 180 = -180.
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(135)), 700, 1e-12);
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(180)), 400, 1e-9);
    // Any angle: 360 deg on is the same direction.
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(-45 + 720)), 1000, 1e-9);
    BOOST_CHECK_CLOSE(b.magnitudeAt(rad(135 - 360)), 700, 1e-9);
    // A boundary that does not start at -180: the wrap segment crosses 180.
    const PushBoundary c({-90, 0, 90}, {600, 900, 1200}, "test");
    BOOST_CHECK_CLOSE(c.magnitudeAt(rad(180)), 900, 1e-9);   // half way from 1200 (90) to 600 (270 = -90)
    BOOST_CHECK_CLOSE(c.magnitudeAt(rad(-135)), 750, 1e-9);  // three quarters of the way
}

BOOST_AUTO_TEST_CASE(rejects_bad_boundaries_naming_what_is_wrong) {
    BOOST_CHECK_EXCEPTION(PushBoundary({0, 90}, {1, 2}, "src"), InputError, [](const InputError& e) { return says(e, {"src", "at least 3"}); });
    BOOST_CHECK_EXCEPTION(PushBoundary({0, 90, 45}, {1, 2, 3}, "src"), InputError,
                          [](const InputError& e) { return says(e, {"src", "[2] = 45", "increasing"}); });
    BOOST_CHECK_EXCEPTION(PushBoundary({0, 90, 200}, {1, 2, 3}, "src"), InputError, [](const InputError& e) { return says(e, {"200", "-180..180"}); });
    BOOST_CHECK_EXCEPTION(PushBoundary({-180, 0, 180}, {1, 2, 3}, "src"), InputError, [](const InputError& e) { return says(e, {"360"}); });
    BOOST_CHECK_EXCEPTION(PushBoundary({0, 90, 180}, {1, 0, 3}, "src"), InputError, [](const InputError& e) { return says(e, {"[1] = 0", "> 0"}); });
    BOOST_CHECK_EXCEPTION(PushBoundary({0, 90, 180}, {1, 2}, "src"), InputError, [](const InputError& e) { return says(e, {"3 directions but 2"}); });
    BOOST_CHECK_THROW(PushBoundary().magnitudeAt(0), std::logic_error);
}

BOOST_AUTO_TEST_CASE(reads_a_regions_json_strictly) {
    test::ScratchDir dir("push_boundary_json");
    const auto good = dir.write("region.json", R"({"area_N2": 1, "max_survived_N_by_direction": [
        {"direction_deg": -120, "max_survived_N": 500, "censored": false},
        {"direction_deg": 0, "max_survived_N": 900.5},
        {"direction_deg": 120, "max_survived_N": 700}]})");
    const PushBoundary b = loadPushBoundaryJson(good.string());
    BOOST_CHECK_EQUAL(b.getDirectionsDeg().size(), 3u);
    BOOST_CHECK_CLOSE(b.magnitudeAt(0), 900.5, 1e-12);
    const auto missing = dir.write("missing.json", R"({"area_N2": 1})");
    BOOST_CHECK_EXCEPTION(loadPushBoundaryJson(missing.string()), InputError,
                          [](const InputError& e) { return says(e, {"missing.json", "max_survived_N_by_direction"}); });
    const auto row = dir.write("row.json", R"({"max_survived_N_by_direction": [{"direction_deg": 0}]})");
    BOOST_CHECK_EXCEPTION(loadPushBoundaryJson(row.string()), InputError,
                          [](const InputError& e) { return says(e, {"row.json", "[0].max_survived_N"}); });
    const auto text = dir.write("text.json", "not json");
    BOOST_CHECK_EXCEPTION(loadPushBoundaryJson(text.string()), InputError, [](const InputError& e) { return says(e, {"text.json", "JSON"}); });
    BOOST_CHECK_EXCEPTION(loadPushBoundaryJson((dir.path() / "none.json").string()), InputError,
                          [](const InputError& e) { return says(e, {"none.json", "cannot open"}); });
}

BOOST_AUTO_TEST_CASE(the_recovery_task_draws_scaled_boundary_magnitudes_clamped_to_its_range) {
    RecoveryTaskConfig c;
    c.push_min = 100;
    c.push_max = 2000;
    BOOST_CHECK_EQUAL(c.drawPushMagnitude(0.25, 0.3), 100 + 1900 * 0.25);  // no boundary: uniform
    c.push_boundary = PushBoundary({-90, 0, 90}, {600, 1000, 1800}, "test");
    c.push_boundary_scale_min = 0.8;
    c.push_boundary_scale_max = 1.2;
    BOOST_CHECK_CLOSE(c.drawPushMagnitude(0.0, 0.0), 800, 1e-12);
    BOOST_CHECK_CLOSE(c.drawPushMagnitude(0.5, 0.0), 1000, 1e-12);
    BOOST_CHECK_CLOSE(c.drawPushMagnitude(0.75, rad(-90)), 660, 1e-12);
    BOOST_CHECK_EQUAL(c.drawPushMagnitude(1.0, rad(90)), 2000);  // 2160 N clamped to push_max
    c.push_min = 700;
    BOOST_CHECK_EQUAL(c.drawPushMagnitude(0.0, rad(-90)), 700);  // 480 N clamped to push_min
}

BOOST_AUTO_TEST_CASE(the_boundary_round_trips_through_device_toml_and_reads_from_a_file) {
    test::ScratchDir dir("push_boundary_toml");
    dir.write("region.json", R"({"max_survived_N_by_direction": [
        {"direction_deg": -90, "max_survived_N": 612.5}, {"direction_deg": 0, "max_survived_N": 1000},
        {"direction_deg": 90, "max_survived_N": 1777.25}]})");
    // The file is found relative to the config file, not the working directory.
    const auto cfg = dir.write("train.toml", "[env]\npush_boundary_file = \"region.json\"\npush_boundary_scale_min = 0.9\n"
                                             "push_boundary_scale_max = 1.3\n");
    const RecoveryTaskConfig c = loadRecoveryTaskConfig(cfg.string());
    BOOST_REQUIRE(!c.push_boundary.empty());
    BOOST_CHECK_EQUAL(c.push_boundary.getMagnitudesN()[2], 1777.25);
    BOOST_CHECK_EQUAL(c.push_boundary_scale_max, 1.3);
    // device.toml records the boundary itself, so a trained device does not depend on the file.
    const auto dev = dir.write("device.toml", formatRecoveryTaskConfig(c));
    std::filesystem::remove(dir.path() / "region.json");
    const RecoveryTaskConfig back = loadRecoveryTaskConfig(dev.string());
    BOOST_CHECK(back.push_boundary.getDirectionsDeg() == c.push_boundary.getDirectionsDeg());
    BOOST_CHECK(back.push_boundary.getMagnitudesN() == c.push_boundary.getMagnitudesN());
    BOOST_CHECK_EQUAL(back.push_boundary_scale_min, 0.9);
    BOOST_CHECK_EQUAL(back.push_boundary_scale_max, 1.3);
    // Without a boundary device.toml writes none and reads back none.
    const auto plain = dir.write("plain.toml", formatRecoveryTaskConfig(RecoveryTaskConfig{}));
    BOOST_CHECK(loadRecoveryTaskConfig(plain.string()).push_boundary.empty());
    // Errors name the key.
    const auto both = dir.write("both.toml", "[env]\npush_boundary_file = \"x.json\"\npush_boundary_N = [1, 2, 3]\n");
    BOOST_CHECK_EXCEPTION(loadRecoveryTaskConfig(both.string()), InputError,
                          [](const InputError& e) { return says(e, {"both.toml", "push_boundary_file", "one of them"}); });
    const auto gone = dir.write("gone.toml", "[env]\npush_boundary_file = \"region.json\"\n");
    BOOST_CHECK_EXCEPTION(loadRecoveryTaskConfig(gone.string()), InputError, [](const InputError& e) { return says(e, {"region.json", "cannot open"}); });
    const auto scale = dir.write("scale.toml", "[env]\npush_boundary_scale_min = 1.2\npush_boundary_scale_max = 1.1\n");
    BOOST_CHECK_EXCEPTION(loadRecoveryTaskConfig(scale.string()), InputError,
                          [](const InputError& e) { return says(e, {"push_boundary_scale_max", "1.1"}); });
    const auto ragged = dir.write("ragged.toml", "[env]\npush_boundary_directions_deg = [0, 90, 180]\npush_boundary_N = [1, 2]\n");
    BOOST_CHECK_EXCEPTION(loadRecoveryTaskConfig(ragged.string()), InputError,
                          [](const InputError& e) { return says(e, {"ragged.toml", "push_boundary_directions_deg", "3 directions but 2"}); });
}
