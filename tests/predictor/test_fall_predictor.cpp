// Unit: feature scaling round-trips, a separable synthetic set is learned perfectly (and the dense
// prediction equals libsvm's), the metrics by hand, a malformed predictor directory is an error.
#define BOOST_TEST_MODULE predictor_fall_predictor
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <random>

#include <libsvm/svm.h>

#include "predictor/fall_predictor.h"
#include "tasks/falls/fall_predictor_training.h"
#include "predictor/svm_scaling.h"
#include "predictor/svm_training.h"
#include "config/data_paths.h"
#include "config/input_error.h"
#include "tests/scratch_dir.h"

using namespace exoguard;
using namespace exoguard::learning;
using exoguard::learning::test::ScratchDir;

BOOST_AUTO_TEST_CASE(scaling_round_trips_exactly) {
    ScratchDir dir("scaling");
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<std::vector<double>> rows(50, std::vector<double>(4));
    for (auto& r : rows) r = {3 + 0.1 * n(rng), -1e3 * n(rng), 1e-6 * n(rng), 7.0};  // last: constant
    const FeatureScaling s = FeatureScaling::fit(rows, {"a", "b", "c", "d"});
    BOOST_CHECK_EQUAL(s.scale[3], 1.0);  // a constant feature is not divided by zero
    s.save((dir.path() / "scaling.txt").string());
    const FeatureScaling t = FeatureScaling::load((dir.path() / "scaling.txt").string());
    BOOST_CHECK(t.names == s.names);
    BOOST_CHECK(t.offset == s.offset);  // bit for bit (17 digits)
    BOOST_CHECK(t.scale == s.scale);
    BOOST_CHECK(t.apply(rows[7]) == s.apply(rows[7]));
    // Scaled columns have mean 0 and SD 1.
    double m = 0, v = 0;
    for (const auto& r : rows) m += s.apply(r)[1];
    m /= rows.size();
    for (const auto& r : rows) v += std::pow(s.apply(r)[1] - m, 2);
    BOOST_CHECK_SMALL(m, 1e-12);
    BOOST_CHECK_CLOSE(v / rows.size(), 1.0, 1e-9);
    // A bad scale is an error naming the file and line.
    dir.write("bad.txt", "# exoguard feature scaling v1\nfeature,offset,scale\na,0,-1\n");
    try {
        FeatureScaling::load((dir.path() / "bad.txt").string());
        BOOST_FAIL("accepted a negative scale");
    } catch (const InputError& e) {
        BOOST_CHECK(test::contains(e.what(), "bad.txt: line 3"));
    }
}

namespace {
/// Samples whose imu+encoder features separate by the sign of dw_x, with a margin.
std::vector<FallSample> separableSamples(int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<FallSample> out;
    for (int i = 0; i < n; ++i) {
        FallSample s;
        s.index = i;
        s.fell = i % 2 == 1;
        s.reading.dw_GE = SimTK::Vec3((s.fell ? 1.0 : -1.0) * (2.0 + 3.0 * (u(rng) + 1)), 20 * u(rng), 20 * u(rng));
        s.reading.w_GE = SimTK::Vec3(u(rng), u(rng), u(rng));
        s.reading.hip_q = {0.3 * u(rng), 0.3 * u(rng), 0, 0};
        s.reading.hip_u = {2 * u(rng), 2 * u(rng), 0, 0};
        s.push.direction = u(rng) * SimTK::Pi / 2;
        out.push_back(s);
    }
    return out;
}
}  // namespace

BOOST_AUTO_TEST_CASE(separable_set_is_learned_perfectly) {
    ScratchDir dir("separable");
    FallDataset data;
    data.header = {{"definition", {{"horizon_s", 2.0}, {"sensor_delay_s", 0.04}}}};
    data.samples = separableSamples(300, 1);
    PredictorTrainOptions opt;
    opt.sensors = model::SensorSet::ImuEncoder;
    opt.C_grid = {1, 100};
    opt.gamma_grid = {0.03, 0.3};
    opt.data_path = "synthetic";
    const PredictorTrainResult r = trainFallPredictor(data, opt, dir.path().string());
    BOOST_CHECK_EQUAL(r.cv_accuracy, 1.0);
    BOOST_CHECK_EQUAL(r.metadata["grid"].size(), 4u);
    const FallPredictor p = FallPredictor::load(dir.path().string());
    BOOST_CHECK(p.sensors() == model::SensorSet::ImuEncoder);
    BOOST_CHECK_EQUAL(p.featureCount(), 10);
    BOOST_CHECK_EQUAL(p.horizon(), 2.0);
    // Every training sample and every fresh one on the right side of 0.5.
    svm_model* m = svm_load_model((dir.path() / "model.svm").string().c_str());
    BOOST_REQUIRE(m);
    const FeatureScaling s = FeatureScaling::load((dir.path() / "scaling.txt").string());
    int wrong = 0;
    double maxDiff = 0;
    for (const auto& set : {data.samples, separableSamples(200, 2)})
        for (const FallSample& x : set) {
            const double pf = p.fallProbability(x.reading);
            wrong += (pf >= 0.5) != x.fell;
            const double lib = libsvmProbabilityOfOne(*m, s.apply(model::sensorFeatures(x.reading, p.sensors())));
            maxDiff = std::max(maxDiff, std::abs(pf - lib));
        }
    svm_free_and_destroy_model(&m);
    BOOST_CHECK_EQUAL(wrong, 0);
    BOOST_CHECK_SMALL(maxDiff, 1e-9);  // the dense kernel sum is libsvm's own prediction
    // Training repeats exactly (libsvm's rand() seeded).
    ScratchDir dir2("separable2");
    trainFallPredictor(data, opt, dir2.path().string());
    std::ifstream a(dir.path() / "model.svm"), b(dir2.path() / "model.svm");
    const std::string ta((std::istreambuf_iterator<char>(a)), {}), tb((std::istreambuf_iterator<char>(b)), {});
    BOOST_CHECK(ta == tb);
    // Wrong feature count is an error.
    BOOST_CHECK_THROW(p.fallProbability(std::vector<double>(3, 0.0)), InputError);
}

BOOST_AUTO_TEST_CASE(grouped_folds_keep_each_group_whole_and_balance_the_folds) {
    // 40 rollouts of 4 observations each, two rollouts of one: 162 samples.
    std::vector<long long> groups;
    for (long long g = 0; g < 40; ++g)
        for (int j = 0; j < 4; ++j) groups.push_back(g);
    groups.push_back(40);
    groups.push_back(41);
    const std::vector<int> fold = groupedFolds(groups, 6, 3);
    BOOST_REQUIRE_EQUAL(fold.size(), groups.size());
    std::vector<int> groupsPerFold(6, 0);
    for (std::size_t i = 0; i < groups.size(); ++i) {
        BOOST_REQUIRE(fold[i] >= 0 && fold[i] < 6);
        if (i > 0 && groups[i] == groups[i - 1]) BOOST_CHECK_EQUAL(fold[i], fold[i - 1]);
        if (i == 0 || groups[i] != groups[i - 1]) ++groupsPerFold[static_cast<std::size_t>(fold[i])];
    }
    // 42 groups over 6 folds: 7 each.
    for (int n : groupsPerFold) BOOST_CHECK_EQUAL(n, 7);
    BOOST_CHECK(groupedFolds(groups, 6, 3) == fold);  // deterministic for a seed
    BOOST_CHECK(groupedFolds(groups, 6, 4) != fold);
    BOOST_CHECK_THROW(groupedFolds(groups, 0, 3), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(grouped_cross_validation_does_not_leak_a_group_into_its_own_test_fold) {
    // Labels are random per group and carry no signal, but a group's samples are near copies:
    // random folds would find each test sample's twin in training (accuracy near 1); folds of
    // whole groups leave chance (near 0.5).
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::vector<double>> x;
    std::vector<int> y;
    std::vector<long long> groups;
    for (long long g = 0; g < 120; ++g) {
        const std::vector<double> centre = {3 * u(rng), 3 * u(rng), 3 * u(rng)};
        const int label = u(rng) > 0;
        for (int j = 0; j < 5; ++j) {
            x.push_back({centre[0] + 1e-3 * u(rng), centre[1] + 1e-3 * u(rng), centre[2] + 1e-3 * u(rng)});
            y.push_back(label);
            groups.push_back(g);
        }
    }
    SvmParams p;
    p.C = 1000;
    p.gamma = 30;
    std::vector<long long> each(x.size());
    for (std::size_t i = 0; i < each.size(); ++i) each[i] = static_cast<long long>(i);
    const double leaky = crossValidationAccuracy(x, y, groupedFolds(each, 6, 1), p, 1);
    const double grouped = crossValidationAccuracy(x, y, groupedFolds(groups, 6, 1), p, 1);
    BOOST_CHECK_GT(leaky, 0.95);
    BOOST_CHECK_LT(grouped, 0.7);
    BOOST_CHECK_THROW(crossValidationAccuracy(x, y, std::vector<int>(3, 0), p, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(the_balanced_threshold_by_hand) {
    // Falls rank above recoveries but below 0.5: the best balanced accuracy is at 0.3.
    const std::vector<double> p = {0.05, 0.1, 0.2, 0.3, 0.35, 0.4, 0.1, 0.25};
    const std::vector<int> y = {0, 0, 0, 1, 1, 1, 0, 0};
    BOOST_CHECK_EQUAL(binaryMetrics(p, y).recall, 0.0);
    BOOST_CHECK_EQUAL(balancedAccuracyThreshold(p, y), 0.3);
    const BinaryMetrics m = binaryMetrics(p, y, 0.3);
    BOOST_CHECK_EQUAL(m.recall, 1.0);
    BOOST_CHECK_EQUAL(m.specificity, 1.0);
    // One recovery above a fall: 0.3 keeps all falls at one false alarm (4/5 specificity) and
    // beats 0.35 (2/3 recall, 1 specificity): (1 + 0.8) / 2 > (0.667 + 1) / 2.
    std::vector<double> q = p;
    q[7] = 0.32;
    BOOST_CHECK_EQUAL(balancedAccuracyThreshold(q, y), 0.3);
    BOOST_CHECK(std::isnan(balancedAccuracyThreshold(p, std::vector<int>(8, 0))));
}

BOOST_AUTO_TEST_CASE(persistent_alarm_onsets_by_hand) {
    //                             0  1  2  3  4  5  6  7  8  9 10
    const std::vector<char> alarm = {1, 1, 0, 1, 0, 1, 1, 1, 0, 1, 1};
    using V = std::vector<std::size_t>;
    BOOST_TEST(persistentAlarmOnsets(alarm, 0, 1) == V({0, 3, 5, 9}), boost::test_tools::per_element());
    BOOST_TEST(persistentAlarmOnsets(alarm, 0, 2) == V({1, 6, 10}), boost::test_tools::per_element());
    BOOST_TEST(persistentAlarmOnsets(alarm, 0, 3) == V({7}), boost::test_tools::per_element());
    BOOST_CHECK(persistentAlarmOnsets(alarm, 0, 4).empty());
    // Counting from step 6: the run 5..7 already stands there at 2 steps, so it counts at 6 for
    // L <= 2 and sets in at 7 for L = 3; runs before `from` do not count.
    BOOST_TEST(persistentAlarmOnsets(alarm, 6, 1) == V({6, 9}), boost::test_tools::per_element());
    BOOST_TEST(persistentAlarmOnsets(alarm, 6, 2) == V({6, 10}), boost::test_tools::per_element());
    BOOST_TEST(persistentAlarmOnsets(alarm, 6, 3) == V({7}), boost::test_tools::per_element());
    BOOST_CHECK(persistentAlarmOnsets(alarm, 11, 1).empty());
    BOOST_CHECK_THROW(persistentAlarmOnsets(alarm, 0, 0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(one_class_is_an_error) {
    ScratchDir dir("oneclass");
    FallDataset data;
    data.samples = separableSamples(20, 3);
    for (auto& s : data.samples) s.fell = false;
    PredictorTrainOptions opt;
    BOOST_CHECK_THROW(trainFallPredictor(data, opt, dir.path().string()), InputError);
}

BOOST_AUTO_TEST_CASE(metrics_by_hand) {
    // p: 0.9 (1), 0.8 (0), 0.7 (1), 0.2 (0), 0.1 (1): TP 2, FP 1, FN 1, TN 1.
    const BinaryMetrics m = binaryMetrics({0.9, 0.8, 0.7, 0.2, 0.1}, {1, 0, 1, 0, 1});
    BOOST_CHECK_CLOSE(m.accuracy, 3.0 / 5, 1e-12);
    BOOST_CHECK_CLOSE(m.precision, 2.0 / 3, 1e-12);
    BOOST_CHECK_CLOSE(m.recall, 2.0 / 3, 1e-12);
    // Pairs (pos, neg) with pos above: (0.9,0.8) (0.9,0.2) (0.7,0.2) = 3 of 6.
    BOOST_CHECK_CLOSE(m.roc_auc, 3.0 / 6, 1e-12);
    BOOST_CHECK_CLOSE(binaryMetrics({0.5, 0.5}, {1, 0}).roc_auc, 0.5, 1e-12);  // a tie counts one half
    BOOST_CHECK_CLOSE(m.specificity, 1.0 / 2, 1e-12);                 // TN 1 of 2 negatives
    BOOST_CHECK_CLOSE(m.balanced_accuracy, (2.0 / 3 + 1.0 / 2) / 2, 1e-12);
    BOOST_CHECK_CLOSE(m.majority_class_accuracy, 3.0 / 5, 1e-12);     // 3 falls of 5
}

BOOST_AUTO_TEST_CASE(a_constant_answer_on_rare_falls_scores_high_accuracy_and_half_balanced) {
    // 19 recovered, 1 fall, the predictor always says "recovered": accuracy 0.95 means nothing.
    std::vector<double> p(20, 0.1);
    std::vector<int> y(20, 0);
    y[7] = 1;
    const BinaryMetrics m = binaryMetrics(p, y);
    BOOST_CHECK_CLOSE(m.accuracy, 0.95, 1e-12);
    BOOST_CHECK_CLOSE(m.majority_class_accuracy, 0.95, 1e-12);
    BOOST_CHECK_CLOSE(m.balanced_accuracy, 0.5, 1e-12);
    BOOST_CHECK_EQUAL(m.recall, 0.0);
    BOOST_CHECK_EQUAL(m.specificity, 1.0);
}

BOOST_AUTO_TEST_CASE(missing_files_are_errors) {
    ScratchDir dir("missing");
    try {
        FallPredictor::load(dir.path().string());
        BOOST_FAIL("loaded an empty directory");
    } catch (const InputError& e) {
        BOOST_CHECK(test::contains(e.what(), "metadata.json is missing"));
    }
}

// model.svm is checked line by line before libsvm reads it (libsvm trusts its file: it leaked on a
// header number it could not parse, found by fuzz_svm_model): the tiny predictor of tests/data
// loads, and each corruption of it is an InputError naming the line.
BOOST_AUTO_TEST_CASE(a_malformed_model_svm_is_refused_naming_its_line) {
    const std::string src = exoguard::dataPath("tests/data/tiny_predictor");
    const FallPredictor ok = FallPredictor::load(src);
    BOOST_TEST(ok.supportVectorCount() == 21);
    std::ifstream in(src + "/model.svm");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    BOOST_REQUIRE(lines.size() == 32u && lines[7].rfind("probA ", 0) == 0 && lines[10] == "SV");
    struct Case {
        std::size_t line;     // 0-based line replaced (or, with erase, removed)
        std::string text;
        bool erase;
        std::string message;  // part of the error
    };
    const std::vector<Case> cases = {
        {7, "probA $0.8", false, "model.svm:8: probA value '$0.8' is not a finite number"},
        {7, "probA nan", false, "model.svm:8: probA value 'nan' is not a finite number"},
        {2, "gamma 0.1 0.2", false, "model.svm:3: gamma takes 1 value(s), found 2"},
        {0, "svm_type nu_svc", false, "model.svm:1: svm_type must be c_svc"},
        {3, "nr_class 3", false, "model.svm:4: nr_class must be 2"},
        {3, "weights 1", false, "model.svm:4: unknown header key 'weights'"},
        {4, "rho 0", false, "model.svm:6: rho given twice"},
        {8, "", true, "no probB line in the header"},
        {11, "1.5 2:0.1 1:0.2", false, "model.svm:12: '1:0.2' is not index:value with an index after 2"},
        {11, "1.5 1:0.1 99:0.2", false, "model.svm:12: '99:0.2' is not index:value"},
        {11, "x 1:0.1", false, "model.svm:12: a support vector's coefficient is not a finite number"},
        {31, "", true, "20 support vector lines, the header's total_sv = 21"},
    };
    for (const Case& c : cases) {
        ScratchDir dir("svm_bad");
        for (const char* f : {"metadata.json", "scaling.txt"})
            std::filesystem::copy_file(src + "/" + f, dir.path() / f);
        std::ofstream out(dir.path() / "model.svm");
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (i != c.line) out << lines[i] << '\n';
            else if (!c.erase) out << c.text << '\n';
        out.close();
        try {
            FallPredictor::load(dir.path().string());
            BOOST_ERROR("loaded a model.svm with " + c.message);
        } catch (const InputError& e) {
            BOOST_TEST_INFO(c.message);
            BOOST_CHECK(test::contains(e.what(), c.message));
        }
    }
}
