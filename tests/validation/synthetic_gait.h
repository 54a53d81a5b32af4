#pragma once
// Synthetic walking trials built from Winter's own curves, for the validation tests.
//
// The trial is sampled at 200 Hz with a 1.0 s stride, so the 1 %-grid of the normalised cycle falls
// on samples (every second one) and Winter's piecewise-linear 101-point curve is reproduced exactly.
// Right heel strikes at t = 0.25 + k s, left at 0.75 + k s; contact flags with toe-off at 63 %.

#include <Eigen/Core>

#include <cmath>

#include "validation/gait_trial.h"
#include "validation/winter_reference.h"

namespace exoguard::validation::test {

struct SyntheticOptions {
  double shift_pct = 0;     // curves delayed by this share of the cycle (contact unchanged)
  double scale = 1;         // angles and moments multiplied by this
  int num_strides = 4;
  double stride_duration = 1.0;  // s
  double rate = 200;             // Hz
  double body_mass = 70;         // kg
};

// Value of a 101-point periodic curve at cycle position p (%), linear interpolation.
inline double sampleCycle(const Eigen::VectorXd& c, double p) {
  p = std::fmod(p, 100.0);
  if (p < 0) p += 100.0;
  const double r = std::round(p);
  if (std::abs(p - r) < 1e-9) return c(static_cast<int>(r));
  const int i = static_cast<int>(std::floor(p));
  const double a = p - i;
  return (1 - a) * c(i) + a * c(i + 1);
}

inline GaitTrial makeSyntheticWinterTrial(const WinterReference& w, const SyntheticOptions& o = {}) {
  GaitTrial t;
  t.name = "synthetic stride from Winter (1991)";
  t.body_mass = o.body_mass;
  const double t_end = 0.25 + o.num_strides * o.stride_duration + 0.3;
  const int n = static_cast<int>(std::lround(t_end * o.rate)) + 1;
  t.time = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) / o.rate);
  const char* signals[3] = {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"};
  for (Side s : kSides) {
    const double t_hs0 = s == Side::Right ? 0.25 : 0.25 + 0.5 * o.stride_duration;
    FootSignals& f = t.updFoot(s);
    f.contact.resize(n);
    for (const char* sig : signals) {
      const std::string c = std::string(sig) + "_" + getSideSuffix(s);
      t.q[c].resize(n);
      t.tau[c].resize(n);
    }
    for (int i = 0; i < n; ++i) {
      // Phase on the sample grid, rounded so that exact multiples of 0.5 % stay exact.
      double p = 100.0 * (t.time(i) - t_hs0) / o.stride_duration;
      p = std::round(p * 1e6) / 1e6;
      double pc = std::fmod(p, 100.0);
      if (pc < 0) pc += 100.0;
      f.contact(i) = pc < 63.0 ? 1.0 : 0.0;
      for (const char* sig : signals) {
        const std::string c = std::string(sig) + "_" + getSideSuffix(s);
        t.q[c](i) = o.scale * sampleCycle(w.getCurve(sig).mean, p - o.shift_pct);
        t.tau[c](i) = o.scale * o.body_mass * sampleCycle(w.getCurve(std::string(sig) + "_moment").mean, p - o.shift_pct);
      }
    }
  }
  return t;
}

}  // namespace exoguard::validation::test
