#include "predictor/fall_predictor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <libsvm/svm.h>
#include <nlohmann/json.hpp>

#include "predictor/svm_training.h"
#include "config/input_error.h"

namespace exoguard::learning {

namespace {
constexpr int kMaxFeatures = 64;
}

FallPredictor FallPredictor::load(const std::string& dir) {
    namespace fs = std::filesystem;
    const std::string metaPath = dir + "/metadata.json", svmPath = dir + "/model.svm", scalePath = dir + "/scaling.txt";
    for (const auto& p : {metaPath, svmPath, scalePath})
        if (!fs::exists(p)) throw InputError(fmt::format("predictor {}: {} is missing", dir, p));
    FallPredictor f;
    nlohmann::json meta;
    try {
        meta = nlohmann::json::parse(std::ifstream(metaPath));
        f.m_sensors = model::parseSensorSet(meta.at("sensors").get<std::string>(), metaPath + " sensors");
        f.m_threshold = meta.value("threshold", 0.5);
        f.m_horizon = meta.value("horizon_s", 0.0);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: {}", metaPath, e.what()));
    }
    f.m_scaling = FeatureScaling::load(scalePath);
    f.m_dim = model::sensorFeatureCount(f.m_sensors);
    if (f.m_scaling.size() != f.m_dim)
        throw InputError(fmt::format("{}: {} features, but sensors {} have {}", scalePath, f.m_scaling.size(),
                                     model::toString(f.m_sensors), f.m_dim));
    // libsvm reads as many support vectors as the header's total_sv says and does not notice a file
    // cut short: count the lines after "SV" first.
    long long svLines = -1, totalSv = -1;
    {
        std::ifstream in(svmPath);
        std::string line;
        while (std::getline(in, line)) {
            if (svLines >= 0) {
                if (!line.empty()) ++svLines;
            } else if (line == "SV") {
                svLines = 0;
            } else if (line.rfind("total_sv ", 0) == 0) {
                totalSv = std::atoll(line.c_str() + 9);
            }
        }
    }
    if (svLines < 0 || totalSv < 1 || svLines != totalSv)
        throw InputError(fmt::format("{}: {} support vector lines, the header's total_sv = {}: expected a whole libsvm "
                                     "model file (truncated?)",
                                     svmPath, std::max(svLines, 0LL), totalSv));
    quietLibsvm();
    SvmModelPtr m(svm_load_model(svmPath.c_str()));
    if (!m) throw InputError(fmt::format("{}: not a libsvm model file", svmPath));
    if (m->param.svm_type != C_SVC || m->param.kernel_type != RBF)
        throw InputError(fmt::format("{}: svm_type/kernel_type: expected c_svc with an rbf kernel", svmPath));
    if (m->nr_class != 2 || !svm_check_probability_model(m.get()))
        throw InputError(fmt::format("{}: expected 2 classes and probability information (probA, probB)", svmPath));
    int labels[2];
    svm_get_labels(m.get(), labels);
    if (!((labels[0] == 1 && labels[1] == 0) || (labels[0] == 0 && labels[1] == 1)))
        throw InputError(fmt::format("{}: labels {} {}: expected 0 (recovered) and 1 (fell)", svmPath, labels[0], labels[1]));
    f.m_firstLabelIsFall = labels[0] == 1;
    f.m_gamma = m->param.gamma;
    f.m_rho = m->rho[0];
    f.m_probA = m->probA[0];
    f.m_probB = m->probB[0];
    f.m_sv.assign(static_cast<std::size_t>(m->l) * f.m_dim, 0.0);
    f.m_coef.resize(m->l);
    for (int i = 0; i < m->l; ++i) {
        f.m_coef[i] = m->sv_coef[0][i];
        for (const svm_node* n = m->SV[i]; n->index != -1; ++n) {
            if (n->index < 1 || n->index > f.m_dim)
                throw InputError(fmt::format("{}: support vector {} has feature index {}: expected 1..{}", svmPath, i + 1,
                                             n->index, f.m_dim));
            f.m_sv[static_cast<std::size_t>(i) * f.m_dim + (n->index - 1)] = n->value;
        }
    }
    if (f.m_dim > kMaxFeatures) throw InputError(fmt::format("{}: {} features: at most {}", svmPath, f.m_dim, kMaxFeatures));
    return f;
}

double FallPredictor::fallProbability(const std::vector<double>& features) const {
    if (static_cast<int>(features.size()) != m_dim)
        throw InputError(fmt::format("fall predictor ({}): {} features given, expected {}", model::toString(m_sensors),
                                     features.size(), m_dim));
    double x[kMaxFeatures];
    m_scaling.apply(features.data(), x);
    // libsvm's decision value and Platt sigmoid (svm.cpp: svm_predict_values, sigmoid_predict).
    double dec = 0;
    const double* sv = m_sv.data();
    for (std::size_t i = 0; i < m_coef.size(); ++i, sv += m_dim) {
        double d2 = 0;
        for (int k = 0; k < m_dim; ++k) {
            const double e = x[k] - sv[k];
            d2 += e * e;
        }
        dec += m_coef[i] * std::exp(-m_gamma * d2);
    }
    dec -= m_rho;
    const double fApB = dec * m_probA + m_probB;
    double pFirst = fApB >= 0 ? std::exp(-fApB) / (1.0 + std::exp(-fApB)) : 1.0 / (1.0 + std::exp(fApB));
    pFirst = std::min(std::max(pFirst, 1e-7), 1 - 1e-7);
    return m_firstLabelIsFall ? pFirst : 1.0 - pFirst;
}

double FallPredictor::fallProbability(const model::DeviceReading& reading) const {
    return fallProbability(model::sensorFeatures(reading, m_sensors));
}

}  // namespace exoguard::learning
