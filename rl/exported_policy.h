// The deployed policy: normaliser and mean network in one small file, inference on Eigen only.
//
// This header and exported_policy.cpp need nothing but Eigen and the C++17 standard library, so
// the two files can be copied onto a device as they are.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace exoguard::learning {

/// Deterministic policy a = μ(õ), õ = clip((o − mean) ⊙ invStd, ±clip), μ a tanh MLP, all float32.
///
/// File format, version 2 (little-endian): magic "EXGPOLCY", u32 version, i64 training iteration
/// (PPO iterations done when it was written, -1 if none; version 1 lacks this field), u32 n (observation
/// size), u32 k (action size), u32 L (linear layers), u32 sizes[L+1] (n, hidden…, k),
/// f32 mean[n], f32 invStd[n], f32 clip, f32 θ (per layer: W column-major, then b),
/// f32 logStd[k] (σ of training, for information), u64 FNV-1a checksum of all preceding bytes.
/// The checksum's offset basis is 1469598103934665603, not FNV's published 14695981039346656037 (a digit
/// short since version 1; every shipped file uses it, so it stays): a reader written from this comment
/// must use the same basis (prime 1099511628211).
/// A 53→128→128→23 policy takes about 100 kB.
class ExportedPolicy {
 public:
  /// Loads and checks a file. @throws std::runtime_error naming the file and the field on a
  /// wrong magic, unknown version, bad size, truncation or checksum mismatch.
  static ExportedPolicy load(const std::string& path);
  /// Parses file content. @param source name used in error messages.
  static ExportedPolicy parse(const std::string& bytes, const std::string& source);

  int getObservationSize() const { return m_sizes.front(); }
  int getActionSize() const { return m_sizes.back(); }
  const std::vector<int>& getLayerSizes() const { return m_sizes; }
  const Eigen::VectorXf& getLogStd() const { return m_logStd; }
  /// PPO iterations done when the policy was written: what a training schedule (a walker's servo
  /// gains) is read at. -1: unknown (a version 1 file) or no training history.
  std::int64_t getTrainingIteration() const { return m_trainingIteration; }

  /// a = μ(õ(o)). `observation` (n) and `action` (k) are caller buffers; no heap allocation.
  /// Not thread-safe (uses internal work buffers).
  void calcAction(const float* observation, float* action) const;
  /// Convenience overload (allocates the result).
  Eigen::VectorXf calcAction(const Eigen::VectorXf& observation) const;

 private:
  std::vector<int> m_sizes;
  Eigen::VectorXf m_mean, m_invStd;
  float m_clip = 0;
  std::int64_t m_trainingIteration = -1;
  Eigen::VectorXf m_theta;
  std::vector<Eigen::Index> m_offsets;
  Eigen::VectorXf m_logStd;
  mutable Eigen::VectorXf m_work0, m_work1;
};

}  // namespace exoguard::learning
