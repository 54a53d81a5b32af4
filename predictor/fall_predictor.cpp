#include "predictor/fall_predictor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <libsvm/svm.h>
#include <nlohmann/json.hpp>

#include "predictor/svm_training.h"
#include "config/input_error.h"

namespace exoguard::learning {

namespace {
constexpr int kMaxFeatures = 64;

// A whole number of text, all of it (strtod stops at the first character it cannot use).
bool parseFiniteNumber(const std::string& token, double* value) {
    if (token.empty()) return false;
    char* end = nullptr;
    *value = std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size() && std::isfinite(*value);
}

std::vector<std::string> splitSpaces(const std::string& line) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ') ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ') ++j;
        if (j > i) out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

// libsvm's reader (svm_load_model) trusts its file: it reads as many support vectors as the
// header's total_sv says without noticing a file cut short, leaks on a header line it cannot parse
// and reads numbers with fscanf. So the file is checked here first, line by line, as `exoguard
// train predictor` writes it: a two-class c_svc with an rbf kernel and probabilities, every number
// whole and finite, support vectors of feature indices 1..dim in increasing order, as many as
// total_sv and the sum of nr_sv. @throws InputError naming the line.
void checkLibsvmModelFile(const std::string& path, int dim) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    long long lineNo = 0, totalSv = -1, svLines = 0, nrSvSum = -1;
    bool inSv = false;
    std::set<std::string> seen;
    auto bad = [&](const std::string& what) {
        return InputError(fmt::format("{}:{}: {}: expected a libsvm model file as exoguard train predictor writes it", path,
                                      lineNo, what));
    };
    auto numbers = [&](const std::vector<std::string>& t, std::size_t count, bool integers) {
        if (t.size() != count + 1) throw bad(fmt::format("{} takes {} value(s), found {}", t[0], count, t.size() - 1));
        std::vector<double> v(count);
        for (std::size_t i = 0; i < count; ++i)
            if (!parseFiniteNumber(t[i + 1], &v[i]) || (integers && (v[i] != std::floor(v[i]) || std::abs(v[i]) > 1e9)))
                throw bad(fmt::format("{} value '{}' is not a finite {}", t[0], t[i + 1], integers ? "integer" : "number"));
        return v;
    };
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (inSv) {
            if (line.empty()) continue;
            const std::vector<std::string> t = splitSpaces(line);
            double coef = 0;
            if (t.empty() || !parseFiniteNumber(t[0], &coef)) throw bad("a support vector's coefficient is not a finite number");
            int last = 0;
            for (std::size_t i = 1; i < t.size(); ++i) {
                const std::size_t colon = t[i].find(':');
                double idx = 0, value = 0;
                if (colon == std::string::npos || !parseFiniteNumber(t[i].substr(0, colon), &idx) ||
                    !parseFiniteNumber(t[i].substr(colon + 1), &value) || idx != std::floor(idx) || idx <= last || idx > dim)
                    throw bad(fmt::format("'{}' is not index:value with an index after {} and at most {}", t[i], last, dim));
                last = static_cast<int>(idx);
            }
            ++svLines;
            continue;
        }
        if (line == "SV") {
            inSv = true;
            continue;
        }
        const std::vector<std::string> t = splitSpaces(line);
        if (t.empty()) throw bad("an empty header line");
        if (!seen.insert(t[0]).second) throw bad(t[0] + " given twice");
        if (t[0] == "svm_type") {
            if (t.size() != 2 || t[1] != "c_svc") throw bad("svm_type must be c_svc");
        } else if (t[0] == "kernel_type") {
            if (t.size() != 2 || t[1] != "rbf") throw bad("kernel_type must be rbf");
        } else if (t[0] == "gamma") {
            if (numbers(t, 1, false)[0] <= 0) throw bad("gamma must be > 0");
        } else if (t[0] == "nr_class") {
            if (numbers(t, 1, true)[0] != 2) throw bad("nr_class must be 2");
        } else if (t[0] == "total_sv") {
            totalSv = static_cast<long long>(numbers(t, 1, true)[0]);
            if (totalSv < 1) throw bad("total_sv must be >= 1");
        } else if (t[0] == "rho" || t[0] == "probA" || t[0] == "probB") {
            numbers(t, 1, false);
        } else if (t[0] == "label") {
            numbers(t, 2, true);
        } else if (t[0] == "nr_sv") {
            const std::vector<double> v = numbers(t, 2, true);
            if (v[0] < 0 || v[1] < 0) throw bad("nr_sv must be >= 0");
            nrSvSum = static_cast<long long>(v[0] + v[1]);
        } else if (t[0] == "degree" || t[0] == "coef0") {
            numbers(t, 1, false);
        } else {
            throw bad("unknown header key '" + t[0] + "'");
        }
    }
    for (const char* key : {"svm_type", "kernel_type", "gamma", "nr_class", "total_sv", "rho", "label", "probA", "probB", "nr_sv"})
        if (!seen.count(key)) throw InputError(fmt::format("{}: no {} line in the header (truncated?)", path, key));
    if (!inSv || svLines != totalSv || nrSvSum != totalSv)
        throw InputError(fmt::format("{}: {} support vector lines, the header's total_sv = {} and nr_sv sum to {}: expected a "
                                     "whole libsvm model file (truncated?)",
                                     path, svLines, totalSv, nrSvSum));
}
}  // namespace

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
    checkLibsvmModelFile(svmPath, f.m_dim);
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
