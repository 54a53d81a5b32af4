#include "tasks/falls/fall_predictor_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>
#include <libsvm/svm.h>

#include "config/atomic_file.h"
#include "controllers/rollout.h"
#include "config/input_error.h"
#include "model/simulation.h"

namespace exoguard::learning {

namespace {

std::vector<std::size_t> randomSubset(std::size_t n, int limit, unsigned seed) {
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    if (limit <= 0 || static_cast<std::size_t>(limit) >= n) return idx;
    std::mt19937_64 rng(seed);
    std::shuffle(idx.begin(), idx.end(), rng);
    idx.resize(static_cast<std::size_t>(limit));
    std::sort(idx.begin(), idx.end());
    return idx;
}

template <class T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& idx) {
    std::vector<T> out;
    out.reserve(idx.size());
    for (std::size_t i : idx) out.push_back(v[i]);
    return out;
}

std::vector<std::vector<double>> scaleAll(const FeatureScaling& s, const std::vector<std::vector<double>>& x) {
    std::vector<std::vector<double>> out;
    out.reserve(x.size());
    for (const auto& r : x) out.push_back(s.apply(r));
    return out;
}

void requireBothClasses(const std::vector<int>& y, const std::string& what) {
    const long long pos = std::count(y.begin(), y.end(), 1);
    if (pos == 0 || pos == static_cast<long long>(y.size()))
        throw InputError(fmt::format("{}: {} samples, {} of them falls: a classifier needs both falls and recoveries",
                                     what, y.size(), pos));
}

/// Probabilities of a model fitted (scaling and SVM) on `train` for the rows of `test`.
std::vector<double> fitAndPredict(const std::vector<std::vector<double>>& xTrain, const std::vector<int>& yTrain,
                                  const std::vector<std::vector<double>>& xTest, const SvmParams& params,
                                  unsigned seed, const std::vector<std::string>& names) {
    const FeatureScaling s = FeatureScaling::fit(xTrain, names);
    const SvmProblem prob(scaleAll(s, xTrain), yTrain);
    const SvmModelPtr m = trainSvm(prob, params, seed);
    std::vector<double> p;
    p.reserve(xTest.size());
    for (const auto& r : xTest) p.push_back(libsvmProbabilityOfOne(*m, s.apply(r)));
    return p;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const double pos = q * (v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

nlohmann::json nullIfNan(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// The walker from its start for `duration` with `pushes`; `onStep(t, alarm)` after every control
/// step with the predictor's verdict on the delayed sensors. Returns the fall time or -1.
template <class OnStep>
double monitor(const FallDatasetWalker& walker, const FallPredictor& predictor, const model::SensorConfig& sensorCfg,
               double phaseU, const std::vector<model::Push>& pushes, double duration, OnStep onStep) {
    const model::HumanExoSystem& sys = walker.getSystem();
    SimTK::State s0;
    double phase = 0;
    auto ctrl = walker.start(phaseU, s0, phase);
    model::Simulation sim(sys);
    sim.initialize(s0);
    controllers::RolloutOptions ro;
    ro.duration = duration;
    ro.pushes = pushes;
    ro.sensors = sensorCfg;
    ro.record = false;
    const controllers::RolloutResult res = controllers::runRollout(
        sim, *ctrl, nullptr, ro, [&](const controllers::ControlStep& step, const controllers::StepReport&) {
            onStep(step.getSimulation().getTime(), predictor.predictsFall(step.getSensors()->getDelayed()));
            return controllers::MonitorVerdict::kContinue;
        });
    if (res.diverged) return sim.getTime();  // a diverging run counts as a fall
    return res.fell ? res.fall_time : -1;
}

}  // namespace

std::vector<std::size_t> persistentAlarmOnsets(const std::vector<char>& alarm, std::size_t from, int persistSteps) {
    if (persistSteps < 1) throw std::invalid_argument(fmt::format("persistentAlarmOnsets: persistSteps = {}: expected >= 1", persistSteps));
    std::vector<std::size_t> onsets;
    long long run = 0;
    for (std::size_t i = 0; i < alarm.size(); ++i) {
        run = alarm[i] ? run + 1 : 0;
        if (i < from) continue;
        if (run == persistSteps || (i == from && run > persistSteps)) onsets.push_back(i);
    }
    return onsets;
}

std::vector<std::string> sensorFeatureNames(model::SensorSet set) {
    const std::vector<std::string> w = {"w_GE_x", "w_GE_y", "w_GE_z"}, dw = {"dw_GE_x", "dw_GE_y", "dw_GE_z"},
                                   v = {"v_GCom_x", "v_GCom_y", "v_GCom_z"}, a = {"a_GCom_x", "a_GCom_y", "a_GCom_z"},
                                   hip = {"hip_q_flex_l", "hip_q_flex_r", "hip_u_flex_l", "hip_u_flex_r"};
    std::vector<std::string> out;
    auto add = [&](const std::vector<std::string>& p) { out.insert(out.end(), p.begin(), p.end()); };
    switch (set) {
        case model::SensorSet::Imu: add(w); add(dw); add(v); add(a); break;
        case model::SensorSet::Encoder: add(hip); break;
        case model::SensorSet::ImuEncoder: add(dw); add(w); add(hip); break;
    }
    return out;
}

void fallFeatures(const std::vector<FallSample>& samples, model::SensorSet set, std::vector<std::vector<double>>& x,
                  std::vector<int>& y) {
    x.clear();
    y.clear();
    for (const FallSample& s : samples) {
        x.push_back(model::sensorFeatures(s.reading, set));
        y.push_back(s.fell ? 1 : 0);
    }
}

double balancedAccuracyThreshold(const std::vector<double>& p, const std::vector<int>& y) {
    const long long pos = std::count(y.begin(), y.end(), 1), neg = static_cast<long long>(y.size()) - pos;
    if (pos == 0 || neg == 0) return NAN;
    // Sweep the thresholds from high to low: at each distinct p, everything >= p is predicted a fall.
    std::vector<std::size_t> idx(y.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a] > p[b]; });
    long long tp = 0, fp = 0;
    double best = -1, at = NAN;
    for (std::size_t i = 0; i < idx.size();) {
        std::size_t j = i;
        for (; j < idx.size() && p[idx[j]] == p[idx[i]]; ++j) (y[idx[j]] == 1 ? tp : fp) += 1;
        const double bal = 0.5 * (static_cast<double>(tp) / pos + 1.0 - static_cast<double>(fp) / neg);
        if (bal > best) {
            best = bal;
            at = p[idx[i]];
        }
        i = j;
    }
    return at;
}

BinaryMetrics binaryMetrics(const std::vector<double>& p, const std::vector<int>& y, double threshold) {
    BinaryMetrics m;
    m.n = static_cast<int>(y.size());
    int tp = 0, fp = 0, fn = 0, ok = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const bool pred = p[i] >= threshold;
        tp += pred && y[i] == 1;
        fp += pred && y[i] == 0;
        fn += !pred && y[i] == 1;
        ok += pred == (y[i] == 1);
    }
    m.positives = tp + fn;
    m.accuracy = m.n ? static_cast<double>(ok) / m.n : NAN;
    m.precision = tp + fp ? static_cast<double>(tp) / (tp + fp) : NAN;
    m.recall = tp + fn ? static_cast<double>(tp) / (tp + fn) : NAN;
    const int negatives = m.n - (tp + fn), tn = negatives - fp;
    m.specificity = negatives ? static_cast<double>(tn) / negatives : NAN;
    m.balanced_accuracy = (m.recall + m.specificity) / 2;  // NaN if a class is missing
    m.majority_class_accuracy = m.n ? static_cast<double>(std::max(tp + fn, negatives)) / m.n : NAN;
    // AUC = P(p_pos > p_neg) + P(tie) / 2, from average ranks.
    std::vector<std::size_t> idx(y.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    double rankSumPos = 0;
    for (std::size_t i = 0; i < idx.size();) {
        std::size_t j = i;
        while (j + 1 < idx.size() && p[idx[j + 1]] == p[idx[i]]) ++j;
        const double rank = 0.5 * (i + j) + 1;
        for (std::size_t k = i; k <= j; ++k)
            if (y[idx[k]] == 1) rankSumPos += rank;
        i = j + 1;
    }
    const double nPos = m.positives, nNeg = m.n - m.positives;
    m.roc_auc = nPos > 0 && nNeg > 0 ? (rankSumPos - nPos * (nPos + 1) / 2) / (nPos * nNeg) : NAN;
    return m;
}

PredictorTrainResult trainFallPredictor(const FallDataset& data, const PredictorTrainOptions& opt,
                                        const std::string& outDir) {
    const auto t0 = std::chrono::steady_clock::now();
    if (opt.folds < 2) throw InputError(fmt::format("--folds = {}: expected >= 2", opt.folds));
    std::vector<std::vector<double>> xAll;
    std::vector<int> yAll;
    fallFeatures(data.samples, opt.sensors, xAll, yAll);
    requireBothClasses(yAll, "--data " + opt.data_path);
    const std::vector<std::string> names = sensorFeatureNames(opt.sensors);
    const std::vector<std::size_t> trainIdx = randomSubset(xAll.size(), opt.max_train_samples, opt.seed);
    const std::vector<std::vector<double>> x = pick(xAll, trainIdx);
    const std::vector<int> y = pick(yAll, trainIdx);
    const FeatureScaling scaling = FeatureScaling::fit(x, names);
    const std::vector<std::vector<double>> xs = scaleAll(scaling, x);
    // Grid search on k-fold CV.
    const std::vector<std::size_t> gridIdx = randomSubset(xs.size(), opt.grid_samples, opt.seed + 1);
    const std::vector<int> yGrid = pick(y, gridIdx);
    requireBothClasses(yGrid, "the grid-search subset of --data " + opt.data_path);
    // Folds of whole rollouts: a rollout's observations share its push (fallRolloutGroups).
    const std::vector<long long> groups = pick(fallRolloutGroups(data), trainIdx);
    const std::vector<int> gridFolds = groupedFolds(pick(groups, gridIdx), opt.folds, opt.seed);
    const std::vector<GridPoint> grid =
        gridSearch(pick(xs, gridIdx), yGrid, gridFolds, opt.C_grid, opt.gamma_grid, opt.seed);
    const GridPoint best = *std::max_element(grid.begin(), grid.end(), [](const GridPoint& a, const GridPoint& b) {
        return a.cv_accuracy < b.cv_accuracy;  // the first of equals: the smaller C, then gamma
    });
    // Final model with Platt probabilities on every training sample.
    SvmParams params;
    params.C = best.C;
    params.gamma = best.gamma;
    const SvmProblem problem(xs, y);
    const SvmModelPtr model = trainSvm(problem, params, opt.seed);
    std::filesystem::create_directories(outDir);
    saveSvmModel(*model, outDir + "/model.svm");
    scaling.save(outDir + "/scaling.txt");
    PredictorTrainResult r;
    r.C = best.C;
    r.gamma = best.gamma;
    r.cv_accuracy = best.cv_accuracy;
    r.support_vectors = svm_get_nr_sv(model.get());
    r.train_samples = static_cast<int>(xs.size());
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json& m = r.metadata;
    m["what"] = "fall predictor: libsvm C-SVC, RBF kernel, Platt probabilities; P(fall) of label 1 = fell";
    m["sensors"] = model::toString(opt.sensors);
    m["features"] = names;
    m["threshold"] = 0.5;
    const nlohmann::json def = data.header.value("definition", nlohmann::json::object());
    m["horizon_s"] = def.value("horizon_s", 0.0);
    m["sensor_delay_s"] = def.value("sensor_delay_s", 0.04);
    m["C"] = best.C;
    m["gamma"] = best.gamma;
    m["cv_folds"] = opt.folds;
    m["cv_accuracy"] = best.cv_accuracy;
    m["grid"] = nlohmann::json::array();
    for (const GridPoint& g : grid) m["grid"].push_back({{"C", g.C}, {"gamma", g.gamma}, {"cv_accuracy", g.cv_accuracy}});
    m["grid_samples"] = gridIdx.size();
    m["cv_folds_by"] = "rollout (samples of one pushed rollout share a fold)";
    m["train_samples"] = r.train_samples;
    m["train_falls"] = std::count(y.begin(), y.end(), 1);
    m["support_vectors"] = r.support_vectors;
    m["seed"] = opt.seed;
    m["libsvm_version"] = libsvm_version;
    m["data"] = {{"path", opt.data_path}, {"samples", data.samples.size()}, {"definition", def},
                 {"command", data.header.value("command", "")}};
    m["command"] = opt.command;
    m["commit"] = opt.commit;
    m["train_wall_seconds"] = r.wall_seconds;
    writeFileAtomically(outDir + "/metadata.json", m.dump(2) + "\n");
    return r;
}

nlohmann::ordered_json evaluateFallPredictor(const std::string& dir, const FallDataset& data,
                                             const FallDatasetWalker* walker, const PredictorEvaluationOptions& opt) {
    const FallPredictor predictor = FallPredictor::load(dir);
    nlohmann::json meta = nlohmann::json::parse(std::ifstream(dir + "/metadata.json"));
    const model::SensorSet set = predictor.sensors();
    const std::vector<std::string> names = sensorFeatureNames(set);
    SvmParams params;
    params.C = meta.at("C").get<double>();
    params.gamma = meta.at("gamma").get<double>();
    const unsigned seed = opt.seed;
    nlohmann::ordered_json j;
    j["predictor"] = dir;
    j["sensors"] = model::toString(set);
    j["C"] = params.C;
    j["gamma"] = params.gamma;
    j["support_vectors"] = predictor.supportVectorCount();
    // k-fold cross-validation: out-of-fold probabilities (scaling and SVM fitted per fold).
    std::vector<std::vector<double>> xAll;
    std::vector<int> yAll;
    fallFeatures(data.samples, set, xAll, yAll);
    requireBothClasses(yAll, "the evaluation data");
    const std::vector<std::size_t> sub = randomSubset(xAll.size(), opt.max_samples, seed);
    const auto x = pick(xAll, sub);
    const auto y = pick(yAll, sub);
    // Folds of whole rollouts: a rollout's observations share its push (fallRolloutGroups).
    const std::vector<int> fold = groupedFolds(pick(fallRolloutGroups(data), sub), opt.folds, seed);
    std::vector<double> prob(x.size(), NAN);
    for (int f = 0; f < opt.folds; ++f) {
        std::vector<std::size_t> tr, te;
        for (std::size_t i = 0; i < x.size(); ++i) (fold[i] == f ? te : tr).push_back(i);
        const std::vector<double> p = fitAndPredict(pick(x, tr), pick(y, tr), pick(x, te), params, seed, names);
        for (std::size_t k = 0; k < te.size(); ++k) prob[te[k]] = p[k];
    }
    const BinaryMetrics cv = binaryMetrics(prob, y);
    j["cv_folds"] = opt.folds;
    j["cv_folds_by"] = "rollout";
    j["cv_samples"] = cv.n;
    j["cv_falls"] = cv.positives;
    j["cv_accuracy"] = nullIfNan(cv.accuracy);
    j["precision"] = nullIfNan(cv.precision);
    j["recall"] = nullIfNan(cv.recall);
    j["specificity"] = nullIfNan(cv.specificity);
    j["balanced_accuracy"] = nullIfNan(cv.balanced_accuracy);
    j["majority_class_accuracy"] = nullIfNan(cv.majority_class_accuracy);
    j["roc_auc"] = nullIfNan(cv.roc_auc);
    // On rare falls 0.5 favours the majority; the threshold of the best balanced accuracy shows
    // what the ranking allows. Chosen on these same out-of-fold probabilities: optimistic.
    {
        const double t = balancedAccuracyThreshold(prob, y);
        const BinaryMetrics b = binaryMetrics(prob, y, std::isfinite(t) ? t : 0.5);
        j["balanced_threshold"] = nullIfNan(t);
        j["at_balanced_threshold"] = {{"note", "threshold chosen on the same out-of-fold probabilities"},
                                      {"recall", nullIfNan(b.recall)},
                                      {"specificity", nullIfNan(b.specificity)},
                                      {"precision", nullIfNan(b.precision)},
                                      {"balanced_accuracy", nullIfNan(b.balanced_accuracy)}};
    }
    // Held-out push condition: train on directions below the limit, test on those at or above it.
    {
        std::vector<std::size_t> tr, te;
        for (std::size_t i = 0; i < sub.size(); ++i) {
            const double deg = data.samples[sub[i]].push.direction * 180.0 / SimTK::Pi;
            (deg >= opt.heldout_direction_min_deg ? te : tr).push_back(i);
        }
        j["heldout_condition"] = fmt::format("push directions >= {} deg (to the left) never trained on",
                                             opt.heldout_direction_min_deg);
        j["heldout_samples"] = te.size();
        const auto yTr = pick(y, tr);
        const long long posTr = std::count(yTr.begin(), yTr.end(), 1);
        if (te.empty() || posTr == 0 || posTr == static_cast<long long>(yTr.size())) {
            j["heldout_accuracy"] = nullptr;
        } else {
            const auto p = fitAndPredict(pick(x, tr), yTr, pick(x, te), params, seed, names);
            j["heldout_accuracy"] = nullIfNan(binaryMetrics(p, pick(y, te)).accuracy);
        }
    }
    // Online, with the walker: false alarms on unperturbed walking, warning time before falls.
    if (walker) {
        const nlohmann::json def = data.header.value("definition", nlohmann::json::object());
        const double horizon = def.value("horizon_s", 2.0), window = def.value("observe_window_s", 1.0);
        model::SensorConfig sensorCfg;
        sensorCfg.delay = def.value("sensor_delay_s", 0.04);
        FallPushDistribution d;
        if (def.contains("pushes")) {
            const auto& pj = def["pushes"];
            d.magnitude_min = pj["magnitude_N"][0].get<double>();
            d.magnitude_max = pj["magnitude_N"][1].get<double>();
            d.direction_max_deg = pj["direction_deg"][1].get<double>();
            d.duration = pj["duration_s"].get<double>();
            d.start_min = pj["onset_s"][0].get<double>();
            d.start_max = pj["onset_s"][1].get<double>();
        }
        std::mt19937_64 orng(opt.online_seed);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        // False alarms: alarm onsets not followed by a fall within the horizon, counted from the
        // earliest push onset of the data (the dataset holds no state before it: the first moments
        // settle from the start pose). An alarm "persisting" L control steps sets in when P has
        // been >= the threshold for L steps in a row; L = 1 is the bare predictor's rising edge.
        // Isolated spikes of P on steady walking are then no alarm, at a cost of (L - 1) steps of
        // warning: both are measured over the same runs for each L.
        const std::vector<int> persistMs = {0, 10, 20, 50, 100};
        const double dtMs = 1000.0 * def.value("control_interval_s", 0.002);  // the monitor's step
        std::vector<int> persistSteps;
        for (int ms : persistMs) persistSteps.push_back(1 + static_cast<int>(std::lround(ms / dtMs)));
        const std::size_t nL = persistSteps.size();
        const double settle = d.start_min;
        std::vector<long long> falseAlarms(nL, 0);
        long long unpushedFalls = 0;
        double counted = 0;
        const int episodes = std::max(1, static_cast<int>(std::ceil(opt.walk_seconds / opt.episode_seconds)));
        for (int e = 0; e < episodes; ++e) {
            std::vector<char> alarms;
            std::vector<double> times;
            const double fall = monitor(*walker, predictor, sensorCfg, u01(orng), {}, opt.episode_seconds,
                                        [&](double t, bool alarm) {
                                            times.push_back(t);
                                            alarms.push_back(alarm);
                                        });
            const double end = fall < 0 ? opt.episode_seconds : std::max(0.0, fall - horizon);
            unpushedFalls += fall >= 0;
            counted += std::max(0.0, end - settle);
            const std::size_t from = std::lower_bound(times.begin(), times.end(), settle) - times.begin();
            for (std::size_t l = 0; l < nL; ++l)
                for (std::size_t i : persistentAlarmOnsets(alarms, from, persistSteps[l])) falseAlarms[l] += times[i] < end;
        }
        j["walk_seconds"] = counted;
        j["walk_counted_from_s"] = settle;
        j["walk_episodes"] = episodes;
        j["unpushed_falls"] = unpushedFalls;
        auto perMinute = [&](long long n) { return counted > 0 ? nlohmann::json(n / (counted / 60.0)) : nlohmann::json(nullptr); };
        j["false_alarms"] = falseAlarms[0];
        j["false_alarms_per_minute"] = perMinute(falseAlarms[0]);
        // Lead time: fall time minus the first alarm after the push onset.
        std::vector<std::vector<double>> leads(nL);
        std::vector<int> missed(nL, 0);
        int falls = 0;
        for (int k = 0; k < opt.trials; ++k) {
            const double phaseU = u01(orng);
            model::Push p;
            p.magnitude = (d.magnitude_max - d.magnitude_min) * u01(orng) + d.magnitude_min;  // the data's own pushes
            p.direction = (2 * u01(orng) - 1) * d.direction_max_deg * SimTK::Pi / 180.0;
            p.start = d.start_min + (d.start_max - d.start_min) * u01(orng);
            p.duration = d.duration;
            std::vector<char> alarms;
            std::vector<double> times;
            const double fall = monitor(*walker, predictor, sensorCfg, phaseU, {p}, p.start + window + horizon,
                                        [&](double t, bool alarm) {
                                            times.push_back(t);
                                            alarms.push_back(alarm);
                                        });
            const std::size_t from = std::lower_bound(times.begin(), times.end(), p.start) - times.begin();
            std::vector<double> firstAlarm(nL, -1);
            for (std::size_t l = 0; l < nL; ++l) {
                const std::vector<std::size_t> on = persistentAlarmOnsets(alarms, from, persistSteps[l]);
                if (!on.empty()) firstAlarm[l] = times[on.front()];
            }
            if (fall < 0 || fall < p.start) continue;
            ++falls;
            for (std::size_t l = 0; l < nL; ++l) {
                if (firstAlarm[l] >= 0 && firstAlarm[l] <= fall) leads[l].push_back(1000.0 * (fall - firstAlarm[l]));
                else ++missed[l];
            }
        }
        j["pushed_trials"] = opt.trials;
        j["pushed_falls"] = falls;
        j["falls_warned"] = falls - missed[0];
        j["median_lead_time_ms"] = nullIfNan(percentile(leads[0], 0.5));
        j["p10_lead_time_ms"] = nullIfNan(percentile(leads[0], 0.1));
        nlohmann::ordered_json byPersistence = nlohmann::ordered_json::array();
        for (std::size_t l = 0; l < nL; ++l) {
            nlohmann::ordered_json row;
            row["persistence_ms"] = (persistSteps[l] - 1) * dtMs;
            row["false_alarms_per_minute"] = perMinute(falseAlarms[l]);
            row["falls_warned"] = falls - missed[l];
            row["recall"] = falls > 0 ? nlohmann::json(static_cast<double>(falls - missed[l]) / falls) : nlohmann::json(nullptr);
            row["median_lead_time_ms"] = nullIfNan(percentile(leads[l], 0.5));
            row["p10_lead_time_ms"] = nullIfNan(percentile(leads[l], 0.1));
            byPersistence.push_back(row);
        }
        j["by_alarm_persistence"] = byPersistence;
        // The operating point a device would use: the shortest persistence whose false alarms on unpushed
        // walking are at most kMaxFalseAlarmsPerMinute, with its recall of the pushed falls and lead time.
        constexpr double kMaxFalseAlarmsPerMinute = 1.0;
        nlohmann::ordered_json op = {{"max_false_alarms_per_minute", kMaxFalseAlarmsPerMinute}};
        for (std::size_t l = 0; l < nL; ++l) {
            if (!(counted > 0) || falseAlarms[l] / (counted / 60.0) > kMaxFalseAlarmsPerMinute) continue;
            op.update(byPersistence[l]);
            break;
        }
        if (!op.contains("persistence_ms")) op["note"] = "no persistence up to 100 ms keeps the false alarms this low";
        j["at_most_one_false_alarm_per_minute"] = op;
    } else {
        j["false_alarms_per_minute"] = nullptr;
        j["median_lead_time_ms"] = nullptr;
        j["p10_lead_time_ms"] = nullptr;
    }
    return j;
}

double benchFallPredictorMicroseconds(const FallPredictor& predictor, int calls) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<std::vector<double>> inputs(64, std::vector<double>(predictor.featureCount()));
    for (auto& v : inputs)
        for (double& e : v) e = n(rng);
    volatile double sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) sink = sink + predictor.fallProbability(inputs[i % inputs.size()]);
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / calls;
}

}  // namespace exoguard::learning

namespace exoguard::learning {
SvmPredictBench benchSvmPredict(const std::string& dir) {
    namespace fs = std::filesystem;
    SvmPredictBench b;
    if (fs::exists(dir + "/model.svm")) {
        const FallPredictor p = FallPredictor::load(dir);
        b.microseconds = benchFallPredictorMicroseconds(p);
        b.support_vectors = p.supportVectorCount();
        b.model = dir;
        return b;
    }
    // Two overlapping Gaussian classes in 10-D: a realistic share of support vectors.
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<std::vector<double>> x(2000, std::vector<double>(10));
    std::vector<int> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        y[i] = static_cast<int>(i % 2);
        for (double& e : x[i]) e = n(rng) + (y[i] ? 0.7 : 0.0);
    }
    const fs::path tmp = fs::temp_directory_path() / fmt::format("exoguard_svm_bench_{}", ::getpid());
    fs::create_directories(tmp);
    const FeatureScaling s = FeatureScaling::fit(x, sensorFeatureNames(model::SensorSet::ImuEncoder));
    const SvmProblem prob(scaleAll(s, x), y);
    SvmParams params;
    params.C = 10;
    params.gamma = 0.1;
    const SvmModelPtr m = trainSvm(prob, params, 1);
    saveSvmModel(*m, (tmp / "model.svm").string());
    s.save((tmp / "scaling.txt").string());
    std::ofstream(tmp / "metadata.json") << nlohmann::json{{"sensors", "imu+encoder"}}.dump();
    const FallPredictor p = FallPredictor::load(tmp.string());
    b.microseconds = benchFallPredictorMicroseconds(p);
    b.support_vectors = p.supportVectorCount();
    b.model = "synthetic imu+encoder predictor (2000 samples, C 10, gamma 0.1)";
    std::error_code ec;
    fs::remove_all(tmp, ec);
    return b;
}
}  // namespace exoguard::learning
