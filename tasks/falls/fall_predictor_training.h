// Training and evaluating fall predictors from a fall dataset (issue 7).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tasks/falls/fall_dataset.h"
#include "predictor/fall_predictor.h"
#include "predictor/svm_training.h"
#include "model/sensors.h"

namespace exoguard::learning {

/// Features of one sensor set and the labels (1 = fell) of a dataset's samples.
void fallFeatures(const std::vector<FallSample>& samples, model::SensorSet sensors,
                  std::vector<std::vector<double>>& x, std::vector<int>& y);
std::vector<std::string> sensorFeatureNames(model::SensorSet sensors);

struct PredictorTrainOptions {
    model::SensorSet sensors = model::SensorSet::ImuEncoder;
    std::vector<double> C_grid = {0.1, 1, 10, 100, 1000};
    std::vector<double> gamma_grid = {0.01, 0.03, 0.1, 0.3, 1, 3};
    int folds = 6;
    /// The grid search runs on a random subset of this many samples (0: all); the
    /// final model is trained on all samples (or max_train_samples of them).
    int grid_samples = 4000;
    int max_train_samples = 0;
    unsigned seed = 1;
    std::string command, commit, data_path;
};

struct PredictorTrainResult {
    double C = 0, gamma = 0, cv_accuracy = 0;
    int support_vectors = 0, train_samples = 0;
    double wall_seconds = 0;
    nlohmann::json metadata;
};

/// Grid search, final fit with probabilities, writes DIR/model.svm, DIR/scaling.txt, DIR/metadata.json.
PredictorTrainResult trainFallPredictor(const FallDataset& data, const PredictorTrainOptions& options,
                                        const std::string& outDir);

struct BinaryMetrics {
    double accuracy = 0, precision = 0, recall = 0, roc_auc = 0;
    double specificity = 0;        ///< true negatives / negatives
    double balanced_accuracy = 0;  ///< (recall + specificity) / 2: 0.5 for a constant answer
    /// The accuracy of always answering the commoner label: a walker that rarely falls makes a
    /// high accuracy cheap, so the accuracy means something only against this.
    double majority_class_accuracy = 0;
    int n = 0, positives = 0;
};
/// At `threshold` (a fall is predicted at P >= threshold); ROC AUC by the rank statistic (ties
/// count one half).
BinaryMetrics binaryMetrics(const std::vector<double>& probability, const std::vector<int>& label,
                            double threshold = 0.5);
/// The threshold, among the given probabilities, of the highest balanced accuracy (Youden's J);
/// on rare falls it lies well below 0.5. NaN without both classes.
double balancedAccuracyThreshold(const std::vector<double>& probability, const std::vector<int>& label);

/// The steps i >= `from` at which an alarm that must persist `persistSteps` steps in a row sets in:
/// where the run of consecutive alarms reaches `persistSteps`, and `from` itself if a run that long
/// already stands there. persistSteps = 1 gives the rising edges. @throws std::invalid_argument
/// for persistSteps < 1.
std::vector<std::size_t> persistentAlarmOnsets(const std::vector<char>& alarm, std::size_t from, int persistSteps);

struct PredictorEvaluationOptions {
    int folds = 6;
    unsigned seed = 1;
    int max_samples = 0;  ///< cross-validate on a random subset of this many (0: all)
    /// Held-out push condition: directions at or above this [deg] (to the left) are never trained on.
    double heldout_direction_min_deg = 45.0;
    // Online checks with the walker: the predictor runs every control step on the delayed sensors.
    int trials = 100;            ///< pushed trials for the lead time
    double walk_seconds = 60;    ///< unperturbed walking for the false-alarm rate
    double episode_seconds = 10; ///< unperturbed walking per episode
    unsigned online_seed = 12345;
};

/// Everything `exoguard evaluate predictor` reports (JSON keys of the issue).
nlohmann::ordered_json evaluateFallPredictor(const std::string& predictorDir, const FallDataset& data,
                                             const FallDatasetWalker* walker,
                                             const PredictorEvaluationOptions& options);

/// Mean and spread of one prediction [microseconds] (for exoguard bench).
double benchFallPredictorMicroseconds(const FallPredictor& predictor, int calls = 20000);

}  // namespace exoguard::learning

namespace exoguard::learning {
struct SvmPredictBench {
    double microseconds = 0;
    int support_vectors = 0;
    std::string model;  ///< the predictor directory, or what synthetic model was timed
};
/// Time of one fallProbability call: of the predictor in `dir` if it exists, else of a predictor
/// trained here on a synthetic 10-D, 2000-sample set (the size of a grid-search subset).
SvmPredictBench benchSvmPredict(const std::string& dir);
}  // namespace exoguard::learning
