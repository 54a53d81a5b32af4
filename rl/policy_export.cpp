#include "rl/policy_export.h"

#include "config/atomic_file.h"
#include "rl/binary_io.h"

#include <cfloat>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace exoguard::learning {
namespace {
template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void putFloats(std::string& s, const Eigen::VectorXf& v) {
  s.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
}
}  // namespace

template <class Scalar>
std::string encodeExportedPolicy(const GaussianPolicy<Scalar>& policy,
                                 const RunningNormalizer* normalizer,
                                 std::int64_t trainingIteration) {
  if (trainingIteration < -1)
    throw std::invalid_argument("encodeExportedPolicy: training iteration " +
                                std::to_string(trainingIteration) + " (expected -1 or >= 0)");
  const int n = policy.getObservationSize(), k = policy.getActionSize();
  const auto& sizes = policy.getMeanNetwork().getLayerSizes();
  std::string s = "EXGPOLCY";
  put(s, std::uint32_t(2));
  put(s, std::int64_t(trainingIteration));
  put(s, std::uint32_t(n));
  put(s, std::uint32_t(k));
  put(s, std::uint32_t(sizes.size() - 1));
  for (int w : sizes) put(s, std::uint32_t(w));
  if (normalizer) {
    putFloats(s, normalizer->getMean().cast<float>());
    putFloats(s, normalizer->calcVariance().array().rsqrt().matrix().cast<float>());
    put(s, float(normalizer->getClip()));
  } else {
    putFloats(s, Eigen::VectorXf::Zero(n));
    putFloats(s, Eigen::VectorXf::Ones(n));
    put(s, FLT_MAX);
  }
  putFloats(s, policy.getMeanNetwork().getParameters().template cast<float>());
  putFloats(s, policy.getLogStd().template cast<float>());
  put(s, calcFnv1a64(s.data(), s.size()));
  return s;
}

template <class Scalar>
void writeExportedPolicy(const GaussianPolicy<Scalar>& policy, const RunningNormalizer* normalizer,
                         const std::filesystem::path& path, std::int64_t trainingIteration) {
  writeFileAtomically(path, encodeExportedPolicy(policy, normalizer, trainingIteration));
}

template std::string encodeExportedPolicy<float>(const GaussianPolicy<float>&, const RunningNormalizer*,
                                                 std::int64_t);
template std::string encodeExportedPolicy<double>(const GaussianPolicy<double>&, const RunningNormalizer*,
                                                  std::int64_t);
template void writeExportedPolicy<float>(const GaussianPolicy<float>&, const RunningNormalizer*,
                                         const std::filesystem::path&, std::int64_t);
template void writeExportedPolicy<double>(const GaussianPolicy<double>&, const RunningNormalizer*,
                                          const std::filesystem::path&, std::int64_t);

}  // namespace exoguard::learning
