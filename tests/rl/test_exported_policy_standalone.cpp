// Unit test, built WITHOUT exoguard::learning: learning/exported_policy.cpp compiles and links
// against Eigen alone (the deployment claim), and a policy file written by hand from the format
// described in exported_policy.h gives the actions computed by hand.
// Plain main() (no Boost) so that this target depends on nothing but Eigen.
#include "rl/exported_policy.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

using exoguard::learning::ExportedPolicy;

namespace {
template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}
int failures = 0;
void check(bool ok, const char* what) {
  if (!ok) {
    std::printf("FAIL: %s\n", what);
    ++failures;
  }
}
}  // namespace

int main() {
  // n = 2, k = 1, one hidden tanh layer of width 2: h = tanh(W0 õ + b0), a = W1 h + b1.
  std::string s = "EXGPOLCY";
  put<std::uint32_t>(s, 1);  // version
  put<std::uint32_t>(s, 2);  // n
  put<std::uint32_t>(s, 1);  // k
  put<std::uint32_t>(s, 2);  // linear layers
  for (std::uint32_t w : {2u, 2u, 1u}) put(s, w);
  for (float v : {1.0f, -1.0f}) put(s, v);  // mean
  for (float v : {0.5f, 2.0f}) put(s, v);   // invStd
  put(s, 3.0f);                             // clip
  // W0 = [[1, 2], [0, -1]] column-major, b0 = (0.1, 0.2); W1 = [3, -2], b1 = 0.5.
  for (float v : {1.0f, 0.0f, 2.0f, -1.0f, 0.1f, 0.2f, 3.0f, -2.0f, 0.5f}) put(s, v);
  put(s, -0.7f);  // log σ
  put(s, fnv1a64(s));
  const ExportedPolicy p = ExportedPolicy::parse(s, "hand-made");
  check(p.getObservationSize() == 2 && p.getActionSize() == 1, "sizes");

  const float o[2] = {3.0f, -1.25f};
  // õ = ((3 − 1)·0.5, (−1.25 + 1)·2) = (1, −0.5); h = tanh(1 − 1 + 0.1, 0.5 + 0.2) = tanh(0.1, 0.7)
  const double expected = 3 * std::tanh(0.1) - 2 * std::tanh(0.7) + 0.5;
  float a = 0;
  p.calcAction(o, &a);
  check(std::abs(a - expected) < 1e-6, "action by hand");
  // Clip: õ_0 = (100 − 1)·0.5 → 3.
  const float far[2] = {100.0f, -1.0f};
  p.calcAction(far, &a);
  check(std::abs(a - (3 * std::tanh(3.1) - 2 * std::tanh(0.2) + 0.5)) < 1e-6, "clip");

  std::string bad = s;
  bad[40] ^= 4;
  try {
    ExportedPolicy::parse(bad, "bad.exgp");
    check(false, "corrupt file accepted");
  } catch (const std::runtime_error& e) {
    check(std::string(e.what()).find("'bad.exgp'") != std::string::npos, "error names the file");
  }
  // Version 2: the same policy with the training iteration after the version field.
  std::string v2 = "EXGPOLCY";
  put<std::uint32_t>(v2, 2);
  put<std::int64_t>(v2, 1234);
  v2.append(s, 12, s.size() - 12 - 8);
  put(v2, fnv1a64(v2));
  const ExportedPolicy p2 = ExportedPolicy::parse(v2, "v2");
  check(p.getTrainingIteration() == -1, "version 1 has no training iteration");
  check(p2.getTrainingIteration() == 1234, "version 2 training iteration");
  float a2 = 0;
  p2.calcAction(o, &a2);
  check(std::abs(a2 - expected) < 1e-6, "version 2 action by hand");
  std::string v3 = v2;
  v3[8] = 3;
  v3.resize(v3.size() - 8);
  put(v3, fnv1a64(v3));
  try {
    ExportedPolicy::parse(v3, "v3.exgp");
    check(false, "version 3 accepted");
  } catch (const std::runtime_error& e) {
    check(std::string(e.what()).find("'version'") != std::string::npos, "error names the version field");
  }
  std::printf("%s (%d failures)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
