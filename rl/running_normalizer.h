// Running mean and variance of observations, used to normalise the policy's inputs.
#pragma once

#include <Eigen/Core>

namespace exoguard::learning {

/// Per-component running statistics of o (n) and the map õ = clip((o − mean)/√(var + ε), ±c).
/// Batches are merged with the parallel formula of [Chan, Golub & LeVeque 1979]:
///   n = n_a + n_b, δ = mean_b − mean_a, mean = mean_a + δ n_b/n, M2 = M2_a + M2_b + δ² n_a n_b/n,
/// so merging rank statistics in rank order is deterministic. var = M2/n (population); with
/// n = 0 the map is the identity (then clipped).
class RunningNormalizer {
 public:
  RunningNormalizer() = default;
  /// @param size n; @param clip c > 0 (in standard deviations); @param epsilon ε (variance units).
  explicit RunningNormalizer(int size, double clip = 10.0, double epsilon = 1e-8);

  int getSize() const { return int(m_mean.size()); }
  double getCount() const { return m_count; }
  const Eigen::VectorXd& getMean() const { return m_mean; }
  /// M2 = Σ (o − mean)² (n).
  const Eigen::VectorXd& getSumSquaredDeviations() const { return m_m2; }
  double getClip() const { return m_clip; }
  double getEpsilon() const { return m_epsilon; }
  /// var + ε (n); 1 + ε when no sample has been seen.
  Eigen::VectorXd calcVariance() const;

  /// Adds the columns of `observations` (n × N).
  void update(const Eigen::MatrixXd& observations);
  /// Adds the statistics of another normaliser (same size).
  void merge(const RunningNormalizer& other);
  /// Restores a saved state. @throws std::invalid_argument on a size mismatch or count < 0.
  void setState(double count, const Eigen::VectorXd& mean, const Eigen::VectorXd& m2);

  /// The statistics of the first `size` components alone, same clip and ε: normalises them exactly
  /// as this one does (the map is per component). @throws std::invalid_argument outside [1, n].
  RunningNormalizer head(int size) const;

  /// õ for one observation (n).
  Eigen::VectorXd normalize(const Eigen::VectorXd& observation) const;
  /// Inverse of normalize() for values inside the clip (mean + z·σ); clipped entries come back
  /// at the clip boundary.
  Eigen::VectorXd denormalize(const Eigen::VectorXd& normalized) const;

 private:
  double m_count = 0;
  Eigen::VectorXd m_mean, m_m2;
  double m_clip = 10.0, m_epsilon = 1e-8;
};

}  // namespace exoguard::learning
