// Feature scaling for the SVM (libsvm's model file does not keep it): x' = (x - offset) / scale,
// with the training set's mean and standard deviation, saved beside the model.
#pragma once

#include <string>
#include <vector>

namespace exoguard::learning {

struct FeatureScaling {
    std::vector<std::string> names;
    std::vector<double> offset, scale;  ///< scale > 0 (a constant feature gets 1)

    /// Mean and standard deviation of each column of `rows` (all rows the size of `names`).
    static FeatureScaling fit(const std::vector<std::vector<double>>& rows, std::vector<std::string> names);
    int size() const { return static_cast<int>(offset.size()); }
    void apply(const double* x, double* out) const;
    std::vector<double> apply(const std::vector<double>& x) const;
    /// Text file: a comment line, "feature,offset,scale", one row per feature (17 digits: exact).
    void save(const std::string& path) const;
    /// @throws InputError naming the file, line and value.
    static FeatureScaling load(const std::string& path);
};

}  // namespace exoguard::learning
