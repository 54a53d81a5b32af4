// Unit: labels of obvious cases with the standing controller, determinism for a seed, resume
// equals an uninterrupted run, the file reads back, a resumed file must match the definition.
#define BOOST_TEST_MODULE tasks_fall_dataset
#include <boost/test/unit_test.hpp>

#include <fstream>

#include "tasks/falls/fall_dataset.h"
#include "config/atomic_file.h"
#include "rl/binary_io.h"
#include "config/data_paths.h"
#include <fmt/format.h>
#include "config/input_error.h"
#include "tests/scratch_dir.h"

using namespace exoguard;
using namespace exoguard::learning;
using exoguard::learning::test::ScratchDir;

namespace {
const FallDatasetWalker& standing() {
    static const auto w = makeStandingWalker(model::ModelConfig{});
    return *w;
}

/// Short pushes and horizon so that a sample is ~1 s of simulation.
FallDatasetOptions quickOptions() {
    FallDatasetOptions o;
    o.seed = 7;
    o.samples = 3;
    o.horizon = 0.5;
    o.observe_window = 0.2;
    o.pushes.start_min = 0.1;
    o.pushes.start_max = 0.3;
    o.pushes.magnitude_max = 3000;  // falls and recoveries both
    o.progress = false;
    o.command = "test";
    o.commit = "test";
    return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(huge_push_falls_no_push_recovers) {
    FallDatasetOptions o = quickOptions();
    o.horizon = 1.5;
    const model::Push huge{5000.0, 0.0, 0.3, 0.05};
    const FallSample a = labelPushedState(standing(), o, 0.0, huge, 0.1);
    BOOST_CHECK(a.fell);
    BOOST_CHECK(a.time_to_fall > 0 && a.time_to_fall <= 1.5);
    BOOST_CHECK_CLOSE(a.observe_time, 0.4, 1e-6);
    const model::Push none{0.0, 0.0, 0.3, 0.05};
    const FallSample b = labelPushedState(standing(), o, 0.0, none, 0.1);
    BOOST_CHECK(!b.fell);
    BOOST_CHECK_EQUAL(b.time_to_fall, -1);
    // The device's reading is 40 ms old: 30 ms into the push the person moves forward, the
    // delayed COM velocity is still that of standing.
    const FallSample c = labelPushedState(standing(), o, 0.0, huge, 0.03);
    BOOST_CHECK_GT(c.v_GCom[0], 0.5);
    BOOST_CHECK_SMALL(c.reading.v_GCom[0], 0.02);
    BOOST_CHECK_GT(a.reading.v_GCom[0], 1.0);  // 100 ms in, the device sees it
}

BOOST_AUTO_TEST_CASE(same_seed_same_file_other_seed_other_file) {
    ScratchDir dir("determinism");
    const FallDatasetOptions o = quickOptions();
    const auto pa = (dir.path() / "a.csv").string(), pb = (dir.path() / "b.csv").string(),
               pc = (dir.path() / "c.csv").string();
    const FallDatasetSummary sa = generateFallDataset(standing(), o, pa);
    BOOST_CHECK_EQUAL(sa.written, 3);
    generateFallDataset(standing(), o, pb);
    BOOST_CHECK(readWholeFile(pa) == readWholeFile(pb));
    FallDatasetOptions other = o;
    other.seed = 8;
    generateFallDataset(standing(), other, pc);
    const FallDataset a = readFallDataset(pa), c = readFallDataset(pc);
    BOOST_REQUIRE_EQUAL(a.samples.size(), 3u);
    BOOST_CHECK_NE(a.samples[0].push.magnitude, c.samples[0].push.magnitude);
    // One sample alone gives the same as in the file (per-sample seeds).
    const FallSample one = simulateFallSample(standing(), o, 2);
    BOOST_CHECK_CLOSE(one.push.magnitude, a.samples[2].push.magnitude, 1e-6);
    BOOST_CHECK_EQUAL(one.fell, a.samples[2].fell);
    BOOST_CHECK_CLOSE(one.reading.v_GCom[0] + 10, a.samples[2].reading.v_GCom[0] + 10, 1e-6);
    BOOST_CHECK_EQUAL(a.header["definition"]["seed"], 7);
    BOOST_CHECK_EQUAL(a.header["definition"]["walker"]["kind"], "standing");
}

BOOST_AUTO_TEST_CASE(resume_equals_an_uninterrupted_run) {
    ScratchDir dir("resume");
    FallDatasetOptions o = quickOptions();
    o.chunk = 1;
    const auto whole = (dir.path() / "whole.csv").string(), cut = (dir.path() / "cut.csv").string();
    generateFallDataset(standing(), o, whole);
    FallDatasetOptions first = o;
    first.stop_after = 1;  // as if killed after the first write
    BOOST_CHECK_EQUAL(generateFallDataset(standing(), first, cut).total, 1);
    {  // and killed in the middle of the next line
        std::ofstream(cut, std::ios::app) << "1,0,0,123.4";
    }
    const FallDatasetSummary s = generateFallDataset(standing(), o, cut);
    BOOST_CHECK_EQUAL(s.skipped, 1);
    BOOST_CHECK_EQUAL(s.written, 2);
    BOOST_CHECK(readWholeFile(whole) == readWholeFile(cut));
    // Nothing left to do: the file stays as it is.
    BOOST_CHECK_EQUAL(generateFallDataset(standing(), o, cut).written, 0);
    BOOST_CHECK(readWholeFile(whole) == readWholeFile(cut));
    // Another definition does not resume into this file.
    FallDatasetOptions changed = o;
    changed.horizon = 0.6;
    try {
        generateFallDataset(standing(), changed, cut);
        BOOST_FAIL("resumed with another horizon");
    } catch (const InputError& e) {
        BOOST_CHECK(test::contains(e.what(), "same definition"));
    }
}

BOOST_AUTO_TEST_CASE(a_rollouts_observations_share_its_push_and_each_has_its_own_label) {
    FallDatasetOptions o = quickOptions();
    o.observations_per_rollout = 5;
    o.horizon = 0.6;
    o.observe_window = 1.0;  // longer than the horizon: an early instant of a late fall is "recovered"
    // Rollouts 0..5: both outcomes among them (pushes up to 3000 N on a standing person).
    int falls = 0, recoveries = 0;
    for (long long r = 0; r < 6; ++r) {
        const std::vector<FallSample> xs = simulateFallRollout(standing(), o, r);
        BOOST_REQUIRE_EQUAL(xs.size(), 5u);
        for (int j = 0; j < 5; ++j) {
            const FallSample& x = xs[static_cast<std::size_t>(j)];
            BOOST_CHECK_EQUAL(x.index, r * 5 + j);
            BOOST_CHECK_EQUAL(x.push.magnitude, xs[0].push.magnitude);
            BOOST_CHECK_EQUAL(x.push.start, xs[0].push.start);
            BOOST_CHECK(x.observe_time >= x.push.start - 1e-9 && x.observe_time <= x.push.start + 1.0 + 1e-9);
            if (x.fell) {
                BOOST_CHECK(x.time_to_fall > 0 && x.time_to_fall <= o.horizon + 1e-9);
            } else {
                BOOST_CHECK_EQUAL(x.time_to_fall, -1);
            }
            // Labels agree with one fall time: fell iff it comes within the horizon.
            for (const FallSample& other : xs)
                if (x.fell && other.fell)
                    BOOST_CHECK_CLOSE(x.observe_time + x.time_to_fall, other.observe_time + other.time_to_fall, 1e-9);
            falls += x.fell;
            recoveries += !x.fell;
        }
        // Sample i alone is the same as in its rollout.
        const FallSample one = simulateFallSample(standing(), o, r * 5 + 3);
        BOOST_CHECK_EQUAL(one.observe_time, xs[3].observe_time);
        BOOST_CHECK_EQUAL(one.fell, xs[3].fell);
    }
    BOOST_CHECK_GT(falls, 0);
    BOOST_CHECK_GT(recoveries, 0);
    // One observation per rollout is the same draw as sample i of a K = 1 dataset.
    FallDatasetOptions k1 = quickOptions();
    const FallSample a = simulateFallSample(standing(), k1, 2), b = simulateFallRollout(standing(), k1, 2).front();
    BOOST_CHECK_EQUAL(a.observe_time, b.observe_time);
    BOOST_CHECK_EQUAL(a.push.magnitude, b.push.magnitude);
}

BOOST_AUTO_TEST_CASE(a_resume_keeps_whole_rollouts) {
    ScratchDir dir("resume_rollouts");
    FallDatasetOptions o = quickOptions();
    o.observations_per_rollout = 2;
    o.samples = 6;
    o.chunk = 1;
    const auto whole = (dir.path() / "whole.csv").string(), cut = (dir.path() / "cut.csv").string();
    generateFallDataset(standing(), o, whole);
    const FallDataset w = readFallDataset(whole);
    BOOST_REQUIRE_EQUAL(w.samples.size(), 6u);
    BOOST_CHECK(fallRolloutGroups(w) == (std::vector<long long>{0, 0, 1, 1, 2, 2}));
    FallDatasetOptions first = o;
    first.stop_after = 1;  // rounds up to the whole first rollout
    BOOST_CHECK_EQUAL(generateFallDataset(standing(), first, cut).total, 2);
    {  // killed after the first line of the next rollout (sample 2), in the middle of its second
        const std::string text = readWholeFile(whole);
        std::size_t s2 = text.find("\n2,") + 1, e2 = text.find('\n', s2) + 1;
        std::ofstream(cut, std::ios::trunc | std::ios::binary) << text.substr(0, e2) << "3,0,0.1";
    }
    const FallDatasetSummary s = generateFallDataset(standing(), o, cut);
    BOOST_CHECK_EQUAL(s.skipped, 2);  // sample 2 alone is half a rollout: dropped and redone
    BOOST_CHECK_EQUAL(s.written, 4);
    BOOST_CHECK(readWholeFile(whole) == readWholeFile(cut));
    FallDatasetOptions odd = o;
    odd.samples = 5;
    try {
        generateFallDataset(standing(), odd, (dir.path() / "odd.csv").string());
        BOOST_FAIL("accepted 5 samples of 2-observation rollouts");
    } catch (const InputError& e) {
        BOOST_CHECK(test::contains(e.what(), "multiple"));
    }
}

BOOST_AUTO_TEST_CASE(bad_files_are_errors) {
    ScratchDir dir("bad");
    BOOST_CHECK_THROW(readFallDataset((dir.path() / "none.csv").string()), InputError);
    const auto p = dir.write("x.csv", "a,b\n1,2\n");
    try {
        readFallDataset(p.string());
        BOOST_FAIL("read a file without the header");
    } catch (const InputError& e) {
        BOOST_CHECK(test::contains(e.what(), "line 1"));
    }
}

BOOST_AUTO_TEST_CASE(a_dataset_finds_its_walker_by_checksum_when_its_directory_moved) {
    const std::string walker = dataPath("tests/data/interim_walker");
    const std::string bytes = readWholeFile(walker + "/policy.exgp");
    const std::string sum = fmt::format("{:016x}", calcFnv1a64(bytes.data(), bytes.size()));
    FallDataset d;
    d.header = {{"definition", {{"walker", {{"kind", "policy"}, {"policy_fnv1a64", sum}}}}},
                {"walker", {{"kind", "policy"}, {"policy_dir", "/nonexistent/clone/trained/walk"}}}};
    BOOST_CHECK_EQUAL(findDatasetWalker(d, {"/nonexistent/other", walker}), walker);
    d.header["walker"]["policy_dir"] = walker;
    BOOST_CHECK_EQUAL(findDatasetWalker(d, {}), walker);
    d.header["definition"]["walker"]["policy_fnv1a64"] = "0000000000000000";
    try {
        findDatasetWalker(d, {walker});
        BOOST_FAIL("took a policy with another checksum");
    } catch (const InputError& e) {
        BOOST_CHECK(test::contains(e.what(), "0000000000000000"));
        BOOST_CHECK(test::contains(e.what(), "--policy"));
    }
    FallDataset standingData;
    standingData.header = {{"definition", {{"walker", {{"kind", "standing"}}}}}};
    BOOST_CHECK_EQUAL(findDatasetWalker(standingData, {}), "standing");
}
