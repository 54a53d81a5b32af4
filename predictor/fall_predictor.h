// The fall predictor on the device (Kumar et al. 2020, Sec. III-B): an RBF SVM with Platt
// probabilities on the scaled features of one sensor set. Loads a directory written by
// `exoguard train predictor` (model.svm, scaling.txt, metadata.json); prediction is a dense
// kernel sum over the support vectors (microseconds), the same numbers as libsvm's
// svm_predict_probability on the saved model. Thread-safe: predictions use no shared buffers.
#pragma once

#include <string>
#include <vector>

#include "predictor/svm_scaling.h"
#include "model/sensors.h"

namespace exoguard::learning {

class FallPredictor {
public:
    /// @throws InputError naming the file and what is wrong (missing, malformed, inconsistent).
    static FallPredictor load(const std::string& dir);
    /// Probability that the person falls within the dataset's horizon, from the (unscaled)
    /// features of sensors() as model::sensorFeatures() gives them (size featureCount()).
    double fallProbability(const std::vector<double>& features) const;
    /// The same from a device reading (features of sensors() taken from it).
    double fallProbability(const model::DeviceReading& reading) const;
    /// fallProbability >= threshold(): the recovery policy should take over.
    bool predictsFall(const model::DeviceReading& reading) const { return fallProbability(reading) >= threshold(); }
    model::SensorSet sensors() const { return m_sensors; }
    int featureCount() const { return m_dim; }
    int supportVectorCount() const { return static_cast<int>(m_coef.size()); }
    double threshold() const { return m_threshold; }
    double horizon() const { return m_horizon; }  ///< [s], of the training labels

private:
    model::SensorSet m_sensors = model::SensorSet::ImuEncoder;
    FeatureScaling m_scaling;
    int m_dim = 0;
    std::vector<double> m_sv;    // row-major, supportVectorCount() x m_dim, scaled space
    std::vector<double> m_coef;
    double m_rho = 0, m_gamma = 0, m_probA = 0, m_probB = 0;
    bool m_firstLabelIsFall = true;
    double m_threshold = 0.5, m_horizon = 0;
};

}  // namespace exoguard::learning
