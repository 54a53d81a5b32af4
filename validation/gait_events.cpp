#include "validation/gait_events.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "validation/errors.h"

namespace exoguard::validation {

const char* getContactSourceName(ContactSource source) {
  switch (source) {
    case ContactSource::Force: return "vertical ground reaction force";
    case ContactSource::Flag: return "contact flag";
    case ContactSource::FootHeight: return "heel/toe height";
    case ContactSource::None: return "none";
  }
  return "none";
}

double interpolateUniform(const Eigen::VectorXd& t, const Eigen::VectorXd& x, double tq) {
  const int n = static_cast<int>(t.size());
  EXOGUARD_VALIDATION_DEMAND(n >= 2 && x.size() == n);
  const double dt = (t(n - 1) - t(0)) / (n - 1);
  double u = (tq - t(0)) / dt;
  if (u <= 0) return x(0);
  if (u >= n - 1) return x(n - 1);
  int i = static_cast<int>(std::floor(u));
  if (i >= n - 1) i = n - 2;
  // Snap to a sample when u is within rounding of it, so that resampling on the sample grid is exact.
  const double r = std::round(u);
  if (std::abs(u - r) < 1e-9) return x(static_cast<int>(r));
  const double a = u - i;
  return (1 - a) * x(i) + a * x(i + 1);
}

namespace {

struct Interval {
  double start, end;
  bool open_start, open_end;  // touches the start / end of the record: no event there
};

void checkOptions(const GaitEventOptions& o) {
  if (!(o.force_on > 0 && o.force_on < 1))
    throw InputError(fmt::format("GaitEventOptions.force_on: {}, expected in (0, 1) body weights", o.force_on));
  if (!(o.force_off > 0 && o.force_off <= o.force_on))
    throw InputError(fmt::format("GaitEventOptions.force_off: {}, expected in (0, force_on = {}]", o.force_off,
                                 o.force_on));
  if (!(o.min_phase_duration >= 0))
    throw InputError(fmt::format("GaitEventOptions.min_phase_duration: {} s, expected >= 0", o.min_phase_duration));
  if (!(o.min_swing_duration >= o.min_phase_duration))
    throw InputError(fmt::format("GaitEventOptions.min_swing_duration: {} s, expected >= min_phase_duration = {} s",
                                 o.min_swing_duration, o.min_phase_duration));
  if (!(o.min_stride_duration > 0 && o.max_stride_duration > o.min_stride_duration))
    throw InputError(fmt::format("GaitEventOptions: stride duration bounds [{}, {}] s, expected 0 < min < max",
                                 o.min_stride_duration, o.max_stride_duration));
}

}  // namespace

FootEvents detectFootEvents(const GaitTrial& trial, Side side, const GaitEventOptions& o) {
  checkOptions(o);
  const FootSignals& f = trial.getFoot(side);
  const Eigen::VectorXd& t = trial.time;
  const int n = static_cast<int>(t.size());
  FootEvents ev;
  // Contact state per sample, and the interpolated transition time into sample i.
  std::vector<Interval> iv;
  auto run = [&](auto inContactNext, auto crossingTime) {
    bool c = inContactNext(false, 0);
    double start = t(0);
    bool open_start = true;
    for (int i = 1; i < n; ++i) {
      const bool ci = inContactNext(c, i);
      if (ci == c) continue;
      const double tc = crossingTime(ci, i);
      if (c) iv.push_back({start, tc, open_start, false});
      else { start = tc; open_start = false; }
      c = ci;
    }
    if (c) iv.push_back({start, t(n - 1), open_start, true});
  };
  if (f.F_GFoot.cols() == n) {
    ev.source = ContactSource::Force;
    const double w = trial.body_mass * 9.81;
    const double on = o.force_on * w, off = o.force_off * w;
    const Eigen::VectorXd fy = f.F_GFoot.row(1).transpose();
    run([&](bool c, int i) { return c ? !(fy(i) < off) : fy(i) > on; },
        [&](bool to_contact, int i) {
          const double thr = to_contact ? on : off;
          const double a = (thr - fy(i - 1)) / (fy(i) - fy(i - 1));
          return t(i - 1) + std::clamp(a, 0.0, 1.0) * (t(i) - t(i - 1));
        });
  } else if (f.contact.size() == n) {
    ev.source = ContactSource::Flag;
    run([&](bool, int i) { return f.contact(i) > 0.5; }, [&](bool, int i) { return t(i); });
  } else if (f.p_GHeel.cols() == n || f.p_GToe.cols() == n) {
    ev.source = ContactSource::FootHeight;
    Eigen::VectorXd h = Eigen::VectorXd::Constant(n, INFINITY);
    if (f.p_GHeel.cols() == n) h = h.cwiseMin(f.p_GHeel.row(1).transpose());
    if (f.p_GToe.cols() == n) h = h.cwiseMin(f.p_GToe.row(1).transpose());
    run([&](bool, int i) { return h(i) < o.height_on; },
        [&](bool, int i) {
          const double a = (o.height_on - h(i - 1)) / (h(i) - h(i - 1));
          return t(i - 1) + std::clamp(a, 0.0, 1.0) * (t(i) - t(i - 1));
        });
  } else {
    return ev;
  }
  // 1. Touch-down flicker: flight gaps shorter than min_phase_duration join their contacts.
  // 2. Spikes: contacts shorter than min_phase_duration are dropped (before 3, so that a brush of the
  //    ground in mid-swing cannot split a swing into two short gaps that 3 would then fill).
  // 3. Re-plants: a foot that leaves the ground for less than min_swing_duration and lands again
  //    (the stance foot's stutter in pre-swing, a shuffle) has not taken a step; its two contacts are one.
  auto mergeGaps = [](const std::vector<Interval>& in, double min_gap) {
    std::vector<Interval> out;
    for (const Interval& x : in) {
      if (!out.empty() && x.start - out.back().end < min_gap) {
        out.back().end = x.end;
        out.back().open_end = x.open_end;
      } else {
        out.push_back(x);
      }
    }
    return out;
  };
  std::vector<Interval> contacts;
  for (const Interval& x : mergeGaps(iv, o.min_phase_duration))
    if (!(x.end - x.start < o.min_phase_duration && !x.open_start && !x.open_end)) contacts.push_back(x);
  for (const Interval& x : mergeGaps(contacts, o.min_swing_duration)) {
    if (!x.open_start) ev.heel_strike.push_back(x.start);
    if (!x.open_end) ev.toe_off.push_back(x.end);
  }
  return ev;
}

std::vector<Stride> segmentStrides(const FootEvents& e, Side side, const GaitEventOptions& o) {
  checkOptions(o);
  std::vector<Stride> out;
  for (std::size_t k = 0; k + 1 < e.heel_strike.size(); ++k) {
    const double a = e.heel_strike[k], b = e.heel_strike[k + 1];
    int count = 0;
    double to = 0;
    for (double x : e.toe_off)
      if (x > a && x < b) { ++count; to = x; }
    if (count != 1) continue;
    if (b - a < o.min_stride_duration || b - a > o.max_stride_duration) continue;
    out.push_back({side, a, to, b});
  }
  return out;
}

Eigen::VectorXd normalizeStride(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const Stride& s, int num_points) {
  EXOGUARD_VALIDATION_DEMAND(num_points >= 2);
  Eigen::VectorXd out(num_points);
  for (int k = 0; k < num_points; ++k) {
    const double tq = s.t_heel_strike + (static_cast<double>(k) / (num_points - 1)) * s.getDuration();
    out(k) = interpolateUniform(t, x, tq);
  }
  return out;
}

const std::vector<std::string>& getCycleSignalNames() {
  static const std::vector<std::string> n{"hip_flexion",        "knee_flexion",        "ankle_dorsiflexion",
                                          "hip_flexion_moment", "knee_flexion_moment", "ankle_dorsiflexion_moment",
                                          "grf_y",              "grf_x"};
  return n;
}

GaitCycleAnalysis analyzeGaitCycles(const GaitTrial& trial, const GaitEventOptions& o) {
  GaitCycleAnalysis a;
  for (Side s : kSides) {
    LegCycles& leg = a.legs[toIndex(s)];
    leg.side = s;
    leg.events = detectFootEvents(trial, s, o);
    leg.strides = segmentStrides(leg.events, s, o);
    const std::string sfx = getSideSuffix(s);
    std::map<std::string, Eigen::VectorXd> signals;
    const char* joints[3] = {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"};
    for (const char* j : joints) {
      const std::string c = std::string(j) + "_" + sfx;
      if (trial.q.count(c)) signals[j] = trial.q.at(c);
      if (trial.tau.count(c)) signals[std::string(j) + "_moment"] = trial.tau.at(c) / trial.body_mass;
    }
    const FootSignals& f = trial.getFoot(s);
    if (f.F_GFoot.cols() == trial.getNumSamples()) {
      signals["grf_y"] = f.F_GFoot.row(1).transpose() / trial.body_mass;
      signals["grf_x"] = f.F_GFoot.row(0).transpose() / trial.body_mass;
    }
    leg.per_stride.resize(leg.strides.size());
    for (const auto& [name, x] : signals) {
      const int m = static_cast<int>(leg.strides.size());
      if (m == 0) continue;
      Eigen::MatrixXd all(kCyclePoints, m);
      for (int k = 0; k < m; ++k) {
        all.col(k) = normalizeStride(trial.time, x, leg.strides[k]);
        leg.per_stride[k][name] = all.col(k);
      }
      CycleCurve c;
      c.num_strides = m;
      c.mean = all.rowwise().mean();
      c.sd = Eigen::VectorXd::Zero(kCyclePoints);
      if (m > 1)
        for (int i = 0; i < kCyclePoints; ++i)
          c.sd(i) = std::sqrt((all.row(i).array() - c.mean(i)).square().sum() / (m - 1));
      leg.curves[name] = c;
    }
  }
  return a;
}

}  // namespace exoguard::validation
