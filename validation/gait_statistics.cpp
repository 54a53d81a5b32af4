#include "validation/gait_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace exoguard::validation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sample at or just after `time` (heel strikes from flags fall on samples; from forces they are
// interpolated between samples, and the foot has landed by the next one).
int sampleAt(const Eigen::VectorXd& tt, double time) {
  int i = 0;
  while (i + 1 < tt.size() && tt(i) < time) ++i;
  return i;
}

// Horizontal part (x, z of G) of a vector.
Eigen::Vector2d horizontal(const Eigen::Vector3d& v) { return {v.x(), v.z()}; }

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Heading of a horizontal direction [rad], + to the left: 0 along +x, +pi/2 along -z.
double heading(const Eigen::Vector2d& d) { return std::atan2(-d.y(), d.x()); }

}  // namespace

GaitStatistics calcGaitStatistics(const GaitTrial& t, const GaitEventOptions& options) {
  GaitStatistics g;
  const std::array<FootEvents, 2> ev{detectFootEvents(t, Side::Left, options), detectFootEvents(t, Side::Right, options)};
  struct Strike {
    double time;
    int side;
    int sample;
  };
  std::vector<Strike> strikes;
  for (int side = 0; side < 2; ++side)
    for (double hs : ev[side].heel_strike) strikes.push_back({hs, side, sampleAt(t.time, hs)});
  std::sort(strikes.begin(), strikes.end(), [](const Strike& a, const Strike& b) { return a.time < b.time; });

  auto com = [&](int i) { return horizontal(t.p_GCom.col(i)); };
  auto heel = [&](int side, int i) { return horizontal(t.feet[side].p_GHeel.col(i)); };
  std::array<std::vector<double>, 2> length, time;
  std::vector<double> headings;
  for (std::size_t k = 1; k < strikes.size(); ++k) {
    const Strike& a = strikes[k - 1];
    const Strike& b = strikes[k];
    if (a.side == b.side) continue;
    const Eigen::Vector2d d = com(b.sample) - com(a.sample);
    if (!(d.norm() > 1e-9)) continue;  // standing still: no direction to measure along
    const Eigen::Vector2d u = d.normalized();
    length[b.side].push_back((heel(b.side, b.sample) - heel(a.side, a.sample)).dot(u));
    time[b.side].push_back(b.time - a.time);
    headings.push_back(heading(u));
  }
  const int n = t.getNumSamples();
  if (strikes.size() >= 2) {
    double path = 0;
    for (std::size_t k = 1; k < strikes.size(); ++k) path += (com(strikes[k].sample) - com(strikes[k - 1].sample)).norm();
    g.speed_mps = path / (strikes.back().time - strikes.front().time);
  } else {
    g.speed_mps = n > 1 ? (com(n - 1) - com(0)).norm() / (t.time(n - 1) - t.time(0)) : kNaN;
  }
  g.steps = static_cast<int>(time[0].size() + time[1].size());
  const double span = strikes.size() > 1 ? strikes.back().time - strikes.front().time : 0;
  g.cadence_steps_per_min = span > 0 ? 60.0 * static_cast<double>(strikes.size() - 1) / span : kNaN;
  g.step_length_left_m = mean(length[0]);
  g.step_length_right_m = mean(length[1]);
  g.step_time_left_s = mean(time[0]);
  g.step_time_right_s = mean(time[1]);
  g.step_length_symmetry = g.step_length_left_m / g.step_length_right_m;
  g.step_time_symmetry = g.step_time_left_s / g.step_time_right_s;
  if (headings.size() >= 2) {
    // Unwrapped, so that a walker turning through 180 deg reads 180 or more rather than wrapping.
    double total = 0;
    for (std::size_t k = 1; k < headings.size(); ++k)
      total += std::remainder(headings[k] - headings[k - 1], 2 * M_PI);
    g.heading_change_deg = total * 180.0 / M_PI;
  } else {
    g.heading_change_deg = kNaN;
  }
  return g;
}

}  // namespace exoguard::validation
