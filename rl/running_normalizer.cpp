#include "rl/running_normalizer.h"

#include <stdexcept>
#include <string>

namespace exoguard::learning {

RunningNormalizer::RunningNormalizer(int size, double clip, double epsilon)
    : m_mean(Eigen::VectorXd::Zero(size)), m_m2(Eigen::VectorXd::Zero(size)), m_clip(clip),
      m_epsilon(epsilon) {
  if (size < 1 || !(clip > 0) || !(epsilon > 0))
    throw std::invalid_argument("RunningNormalizer: size " + std::to_string(size) + ", clip " +
                                std::to_string(clip) + ", epsilon " + std::to_string(epsilon) +
                                ": expected size >= 1, clip > 0, epsilon > 0");
}

RunningNormalizer RunningNormalizer::head(int size) const {
  if (size < 1 || size > getSize())
    throw std::invalid_argument("RunningNormalizer::head: " + std::to_string(size) + " components of " +
                                std::to_string(getSize()) + ", expected [1, " + std::to_string(getSize()) + "]");
  RunningNormalizer h(size, m_clip, m_epsilon);
  h.setState(m_count, m_mean.head(size), m_m2.head(size));
  return h;
}

Eigen::VectorXd RunningNormalizer::calcVariance() const {
  if (m_count <= 0) return Eigen::VectorXd::Constant(getSize(), 1.0 + m_epsilon);
  return (m_m2 / m_count).array() + m_epsilon;
}

void RunningNormalizer::update(const Eigen::MatrixXd& observations) {
  if (observations.rows() != getSize())
    throw std::invalid_argument("RunningNormalizer::update: observations have " +
                                std::to_string(observations.rows()) + " rows, expected " +
                                std::to_string(getSize()));
  if (observations.cols() == 0) return;
  RunningNormalizer batch(getSize(), m_clip, m_epsilon);
  batch.m_count = double(observations.cols());
  batch.m_mean = observations.rowwise().mean();
  batch.m_m2 = (observations.colwise() - batch.m_mean).array().square().rowwise().sum();
  merge(batch);
}

void RunningNormalizer::merge(const RunningNormalizer& other) {
  if (other.getSize() != getSize())
    throw std::invalid_argument("RunningNormalizer::merge: sizes differ (" +
                                std::to_string(getSize()) + " vs " +
                                std::to_string(other.getSize()) + ")");
  if (other.m_count <= 0) return;
  const double n = m_count + other.m_count;
  const Eigen::VectorXd delta = other.m_mean - m_mean;
  m_mean += delta * (other.m_count / n);
  m_m2 += other.m_m2 + delta.array().square().matrix() * (m_count * other.m_count / n);
  m_count = n;
}

void RunningNormalizer::setState(double count, const Eigen::VectorXd& mean,
                                 const Eigen::VectorXd& m2) {
  if (mean.size() != getSize() || m2.size() != getSize() || !(count >= 0))
    throw std::invalid_argument("RunningNormalizer::setState: size " +
                                std::to_string(mean.size()) + "/" + std::to_string(m2.size()) +
                                " (expected " + std::to_string(getSize()) + "), count " +
                                std::to_string(count) + " (expected >= 0)");
  m_count = count;
  m_mean = mean;
  m_m2 = m2;
}

Eigen::VectorXd RunningNormalizer::normalize(const Eigen::VectorXd& observation) const {
  if (observation.size() != getSize())
    throw std::invalid_argument("RunningNormalizer::normalize: observation has " +
                                std::to_string(observation.size()) + " entries, expected " +
                                std::to_string(getSize()));
  const Eigen::ArrayXd z = (observation - m_mean).array() / calcVariance().array().sqrt();
  return z.max(-m_clip).min(m_clip).matrix();
}

Eigen::VectorXd RunningNormalizer::denormalize(const Eigen::VectorXd& z) const {
  if (z.size() != getSize())
    throw std::invalid_argument("RunningNormalizer::denormalize: vector has " +
                                std::to_string(z.size()) + " entries, expected " +
                                std::to_string(getSize()));
  return (m_mean.array() + z.array() * calcVariance().array().sqrt()).matrix();
}

}  // namespace exoguard::learning
