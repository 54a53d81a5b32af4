// libsvm C-SVC with an RBF kernel: training with a seeded rand() (libsvm shuffles its folds and
// its probability fit with rand()), k-fold cross-validation and a (C, gamma) grid search.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct svm_model;
struct svm_node;
struct svm_problem;

namespace exoguard::learning {

/// Scaled features (dense) and labels (0 or 1) as a libsvm problem (owns the nodes).
class SvmProblem {
public:
    SvmProblem(const std::vector<std::vector<double>>& x, const std::vector<int>& y);
    ~SvmProblem();
    SvmProblem(const SvmProblem&) = delete;
    SvmProblem& operator=(const SvmProblem&) = delete;
    const svm_problem& get() const { return *m_problem; }
    int size() const;

private:
    std::vector<svm_node> m_nodes;
    std::vector<svm_node*> m_rows;
    std::vector<double> m_y;
    std::unique_ptr<svm_problem> m_problem;
};

struct SvmParams {
    double C = 1.0;
    double gamma = 0.1;
    bool probability = true;
    double cache_mb = 200;
    double eps = 1e-3;
};

struct SvmModelDeleter {
    void operator()(svm_model* m) const;
};
using SvmModelPtr = std::unique_ptr<svm_model, SvmModelDeleter>;

/// Silences libsvm's progress output (once per process).
void quietLibsvm();
/// Trains after srand(seed). @throws InputError for a problem libsvm rejects.
SvmModelPtr trainSvm(const SvmProblem& problem, const SvmParams& params, unsigned seed);
/// libsvm's k-fold cross-validation accuracy (labels, no probabilities) after srand(seed).
double crossValidationAccuracy(const SvmProblem& problem, const SvmParams& params, int folds, unsigned seed);
/// P(label 1) of a scaled, dense feature vector by libsvm's own svm_predict_probability.
double libsvmProbabilityOfOne(const svm_model& model, const std::vector<double>& x);
/// Saves with svm_save_model. @throws std::runtime_error if it fails.
void saveSvmModel(const svm_model& model, const std::string& path);

/// Cross-validation accuracy (labels, no probabilities) on folds given per sample (0..k-1): for
/// data whose correlated samples must share a fold, which libsvm's own random folds cannot do.
/// @throws std::invalid_argument if `fold` has another size than `x` or a fold is empty.
double crossValidationAccuracy(const std::vector<std::vector<double>>& x, const std::vector<int>& y,
                               const std::vector<int>& fold, const SvmParams& params, unsigned seed);

struct GridPoint {
    double C, gamma, cv_accuracy;
};
/// Every (C, gamma) pair, the CV accuracy of each on the same given folds.
std::vector<GridPoint> gridSearch(const std::vector<std::vector<double>>& x, const std::vector<int>& y,
                                  const std::vector<int>& fold, const std::vector<double>& Cs,
                                  const std::vector<double>& gammas, unsigned seed);

/// The fold (0..folds-1) of each sample when whole groups go to one fold: the distinct groups
/// are shuffled with `seed` and dealt round-robin, so folds differ by at most one group.
std::vector<int> groupedFolds(const std::vector<long long>& groups, int folds, unsigned seed);

}  // namespace exoguard::learning
