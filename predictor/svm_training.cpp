#include "predictor/svm_training.h"

#include <algorithm>
#include <cstdlib>
#include <random>
#include <unordered_map>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <libsvm/svm.h>

#include "config/input_error.h"

namespace exoguard::learning {

namespace {
void printNothing(const char*) {}
}  // namespace

void quietLibsvm() {
    static std::once_flag once;
    std::call_once(once, [] { svm_set_print_string_function(&printNothing); });
}

SvmProblem::SvmProblem(const std::vector<std::vector<double>>& x, const std::vector<int>& y)
    : m_problem(std::make_unique<svm_problem>()) {
    if (x.size() != y.size()) throw std::invalid_argument("SvmProblem: features and labels differ in count");
    const std::size_t d = x.empty() ? 0 : x.front().size();
    m_nodes.resize(x.size() * (d + 1));
    m_rows.resize(x.size());
    m_y.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i].size() != d) throw std::invalid_argument("SvmProblem: rows of different sizes");
        svm_node* row = &m_nodes[i * (d + 1)];
        for (std::size_t k = 0; k < d; ++k) row[k] = {static_cast<int>(k + 1), x[i][k]};
        row[d] = {-1, 0.0};
        m_rows[i] = row;
        m_y[i] = y[i];
    }
    m_problem->l = static_cast<int>(x.size());
    m_problem->y = m_y.data();
    m_problem->x = m_rows.data();
}

SvmProblem::~SvmProblem() = default;
int SvmProblem::size() const { return m_problem->l; }

void SvmModelDeleter::operator()(svm_model* m) const {
    if (m) svm_free_and_destroy_model(&m);
}

namespace {
svm_parameter makeParam(const SvmParams& p) {
    svm_parameter q{};
    q.svm_type = C_SVC;
    q.kernel_type = RBF;
    q.gamma = p.gamma;
    q.C = p.C;
    q.cache_size = p.cache_mb;
    q.eps = p.eps;
    q.shrinking = 1;
    q.probability = p.probability ? 1 : 0;
    q.nr_weight = 0;
    return q;
}

void check(const svm_problem& prob, const svm_parameter& param) {
    if (const char* err = svm_check_parameter(&prob, &param))
        throw InputError(fmt::format("libsvm rejects C = {}, gamma = {}: {}", param.C, param.gamma, err));
    if (prob.l < 2) throw InputError(fmt::format("SVM training needs at least 2 samples, got {}", prob.l));
}
}  // namespace

SvmModelPtr trainSvm(const SvmProblem& problem, const SvmParams& params, unsigned seed) {
    quietLibsvm();
    const svm_parameter param = makeParam(params);
    check(problem.get(), param);
    std::srand(seed);
    return SvmModelPtr(svm_train(&problem.get(), &param));
}

double crossValidationAccuracy(const SvmProblem& problem, const SvmParams& params, int folds, unsigned seed) {
    quietLibsvm();
    SvmParams p = params;
    p.probability = false;
    const svm_parameter param = makeParam(p);
    check(problem.get(), param);
    std::vector<double> target(problem.size());
    std::srand(seed);
    svm_cross_validation(&problem.get(), &param, folds, target.data());
    int ok = 0;
    for (int i = 0; i < problem.size(); ++i) ok += target[i] == problem.get().y[i];
    return static_cast<double>(ok) / problem.size();
}

double libsvmProbabilityOfOne(const svm_model& model, const std::vector<double>& x) {
    std::vector<svm_node> nodes(x.size() + 1);
    for (std::size_t k = 0; k < x.size(); ++k) nodes[k] = {static_cast<int>(k + 1), x[k]};
    nodes[x.size()] = {-1, 0.0};
    const int nr = svm_get_nr_class(&model);
    std::vector<double> prob(static_cast<std::size_t>(std::max(nr, 2)), 0.0);
    std::vector<int> labels(static_cast<std::size_t>(std::max(nr, 2)), 0);
    svm_get_labels(&model, labels.data());
    if (nr < 2) return labels[0] == 1 ? 1.0 : 0.0;
    svm_predict_probability(&model, nodes.data(), prob.data());
    return labels[0] == 1 ? prob[0] : prob[1];
}

void saveSvmModel(const svm_model& model, const std::string& path) {
    if (svm_save_model(path.c_str(), &model) != 0) throw std::runtime_error(fmt::format("{}: cannot save the SVM model", path));
}

double crossValidationAccuracy(const std::vector<std::vector<double>>& x, const std::vector<int>& y,
                               const std::vector<int>& fold, const SvmParams& params, unsigned seed) {
    if (fold.size() != x.size() || y.size() != x.size())
        throw std::invalid_argument("crossValidationAccuracy: features, labels and folds differ in count");
    const int folds = fold.empty() ? 0 : *std::max_element(fold.begin(), fold.end()) + 1;
    SvmParams p = params;
    p.probability = false;
    std::size_t ok = 0;
    for (int f = 0; f < folds; ++f) {
        std::vector<std::vector<double>> xTr;
        std::vector<int> yTr;
        std::vector<std::size_t> te;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (fold[i] == f) {
                te.push_back(i);
            } else {
                xTr.push_back(x[i]);
                yTr.push_back(y[i]);
            }
        }
        if (te.empty() || xTr.empty()) throw std::invalid_argument(fmt::format("crossValidationAccuracy: fold {} is empty or all", f));
        const SvmProblem problem(xTr, yTr);
        const SvmModelPtr model = trainSvm(problem, p, seed);
        std::vector<svm_node> nodes;
        for (std::size_t i : te) {
            nodes.resize(x[i].size() + 1);
            for (std::size_t k = 0; k < x[i].size(); ++k) nodes[k] = {static_cast<int>(k + 1), x[i][k]};
            nodes[x[i].size()] = {-1, 0.0};
            ok += static_cast<int>(svm_predict(model.get(), nodes.data())) == y[i];
        }
    }
    return x.empty() ? 0.0 : static_cast<double>(ok) / x.size();
}

std::vector<GridPoint> gridSearch(const std::vector<std::vector<double>>& x, const std::vector<int>& y,
                                  const std::vector<int>& fold, const std::vector<double>& Cs,
                                  const std::vector<double>& gammas, unsigned seed) {
    std::vector<GridPoint> out;
    for (double C : Cs)
        for (double g : gammas) {
            SvmParams p;
            p.C = C;
            p.gamma = g;
            out.push_back({C, g, crossValidationAccuracy(x, y, fold, p, seed)});
        }
    return out;
}

std::vector<int> groupedFolds(const std::vector<long long>& groups, int folds, unsigned seed) {
    if (folds < 1) throw std::invalid_argument("groupedFolds: folds < 1");
    std::vector<long long> distinct = groups;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::mt19937_64 rng(seed);
    std::shuffle(distinct.begin(), distinct.end(), rng);
    std::unordered_map<long long, int> foldOf;
    for (std::size_t i = 0; i < distinct.size(); ++i) foldOf[distinct[i]] = static_cast<int>(i % folds);
    std::vector<int> out;
    out.reserve(groups.size());
    for (long long g : groups) out.push_back(foldOf.at(g));
    return out;
}

}  // namespace exoguard::learning
