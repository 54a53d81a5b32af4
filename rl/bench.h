// Micro-benchmarks of the learning core for `exoguard bench --json`.
#pragma once

#include "rl/ppo_config.h"

#include <string>

namespace exoguard::learning {

/// One benchmark number.
struct BenchResult {
  std::string name;  ///< JSON key, e.g. "mlp_inference_us"
  double value = 0;  ///< median over repeats
  std::string unit;  ///< "us", "s"
  std::string description;
};

/// "mlp_inference_us": µs per call of the deployed policy (ExportedPolicy::calcAction, float32,
/// normaliser included) for 53 inputs → tanh 128 → tanh 128 → 23 outputs; median of `repeats`
/// blocks of `callsPerRepeat` calls. Weights from a fixed seed.
BenchResult benchMlpInference(int repeats = 7, int callsPerRepeat = 20000);

/// "ppo_update_s_per_4096_samples": wall seconds of one PPO update (runPpoUpdate: 10 epochs,
/// minibatches of 256, Adam, clipping) on 4096 synthetic samples with 53-D observations and a
/// 23-D action, policy and value 2×128 tanh, in `precision`; median of `repeats`.
BenchResult benchPpoUpdate(Precision precision = Precision::kFloat, int repeats = 3);

}  // namespace exoguard::learning
