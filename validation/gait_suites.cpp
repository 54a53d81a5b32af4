#include "validation/gait_suites.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>

#include "validation/errors.h"
#include "validation/gait_metrics.h"

namespace exoguard::validation {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
std::vector<double> nanVector(int n) { return std::vector<double>(n, NAN); }
std::vector<double> pctAxis() {
  std::vector<double> p(kCyclePoints);
  for (int k = 0; k < kCyclePoints; ++k) p[k] = k;
  return p;
}

/// Shared by the five suites: the trial, the references and the stride analysis, computed once.
struct GaitContext {
  std::shared_ptr<const GaitTrial> trial;
  std::shared_ptr<const ReferenceSet> refs;
  GaitSuiteOptions options;
  GaitCycleAnalysis analysis;
};

const CycleCurve* findCurve(const LegCycles& leg, const std::string& name) {
  const auto it = leg.curves.find(name);
  return it == leg.curves.end() ? nullptr : &it->second;
}

std::string sideTitle(Side s) { return s == Side::Left ? "Left" : "Right"; }

const char* kLineStyles =
    "set style line 1 lw 2 dt 2 lc rgb '#1f4e9c'\n"
    "set style line 2 lw 2 lc rgb '#c0392b'\n"
    "set style line 3 lw 2 lc rgb '#e67e22'\n"
    "set style line 4 lw 2 lc rgb '#27ae60'\n";

/// Figure of one cycle signal: reference mean (+- SD band if any) and each leg's mean.
Figure makeCycleFigure(const GaitContext& ctx, const std::string& stem, const std::string& title,
                       const std::string& signal, double scale, const std::string& ylabel, const std::string& ref_label) {
  Figure f;
  f.stem = stem;
  f.title = title;
  const CycleCurve& ref = ctx.refs->winter.getCurve(signal);
  // The band is left out where the SD is a transcriber's floor, not a measured SD.
  std::vector<double> band = ref.sd.size() ? toStd(ref.sd * std::abs(scale)) : nanVector(kCyclePoints);
  bool any_floor = false;
  for (int k = 0; k < static_cast<int>(ref.sd_is_floor.size()); ++k)
    if (ref.sd_is_floor(k) != 0.0) { band[k] = NAN; any_floor = true; }
  DataBlock rb{"ref", {"pct", "mean", "sd"}, {pctAxis(), toStd(ref.mean * scale), band}};
  DataBlock sb{"sim", {"pct", "right_mean", "right_sd", "left_mean", "left_sd"}, {pctAxis()}};
  for (Side s : {Side::Right, Side::Left}) {
    const CycleCurve* c = findCurve(ctx.analysis.getLeg(s), signal);
    sb.values.push_back(c ? toStd(c->mean * scale) : nanVector(kCyclePoints));
    sb.values.push_back(c ? toStd(c->sd * std::abs(scale)) : nanVector(kCyclePoints));
  }
  f.data = {rb, sb};
  std::string plot = std::string(kLineStyles) + "set xlabel 'gait cycle (%), heel strike at 0'\nset ylabel " +
                     "'" + ylabel + "'\nset xrange [0:100]\nplot ";
  if (ref.sd.size()) plot += "$ref using 1:($2-$3):($2+$3) with filledcurves fc rgb '#c8d8f0' fs solid 0.7 title '" +
                             ref_label + " +-1 SD', ";
  // The reference's dashed mean goes last so that it stays visible on top of matching curves.
  plot += "$sim using 1:2 with lines ls 2 title 'motion, right leg', "
          "$sim using 1:4 with lines ls 3 title 'motion, left leg', "
          "$ref using 1:2 with lines ls 1 title '" + ref_label + " mean'";
  f.gnuplot = plot;
  f.caption = fmt::format("Mean over strides of each leg, each stride normalised from its heel strike (0 %) to the "
                          "next (100 %). Strides: right {}, left {}.{}",
                          ctx.analysis.getLeg(Side::Right).strides.size(), ctx.analysis.getLeg(Side::Left).strides.size(),
                          any_floor ? " No band where the source's SD is a transcription toolbox's variance floor." : "");
  return f;
}

// Largest value of a cycle curve over [from, to] % of the cycle (101 points, 1 % apart).
double peakIn(const Eigen::VectorXd& curve, int from, int to) {
  double m = -INFINITY;
  for (int k = from; k <= to && k < curve.size(); ++k) m = std::max(m, curve[k]);
  return m;
}

// Ground reaction forces as a person's: each leg's mean vertical and fore-aft GRF against Winter's
// by shape (Pearson r), and the vertical curve's two peaks (loading response, 0-30 % of the cycle;
// push-off, 30-62 %) by size.
void addGroundForceChecks(const GaitContext& ctx, const Thresholds& th, Section& s) {
  const CycleCurve& refY = ctx.refs->winter.getCurve("grf_y");
  const CycleCurve& refX = ctx.refs->winter.getCurve("grf_x");
  const double ref1 = peakIn(refY.mean, 0, 30), ref2 = peakIn(refY.mean, 30, 62);
  for (Side side : kSides) {
    const LegCycles& leg = ctx.analysis.getLeg(side);
    const std::string p = std::string("gait_cycle.") + getSideName(side) + ".grf";
    if (const CycleCurve* y = findCurve(leg, "grf_y")) {
      s.checks.push_back(th.makeCheck(p + "_vertical_pearson_r", "grf_vertical_pearson_r",
                                      calcPearsonR(y->mean, refY.mean), "shape of the mean vertical GRF against Winter's"));
      const double e1 = 100.0 * (peakIn(y->mean, 0, 30) / ref1 - 1), e2 = 100.0 * (peakIn(y->mean, 30, 62) / ref2 - 1);
      s.checks.push_back(th.makeCheck(p + "_vertical_first_peak_error", "grf_vertical_peak_error", e1,
                                      fmt::format("first vertical GRF peak (0-30 % of the cycle) against Winter's {:.2f} N/kg", ref1)));
      s.checks.push_back(th.makeCheck(p + "_vertical_second_peak_error", "grf_vertical_peak_error", e2,
                                      fmt::format("second vertical GRF peak (30-62 %) against Winter's {:.2f} N/kg", ref2)));
    }
    if (const CycleCurve* x = findCurve(leg, "grf_x"))
      s.checks.push_back(th.makeCheck(p + "_fore_aft_pearson_r", "grf_fore_aft_pearson_r",
                                      calcPearsonR(x->mean, refX.mean), "shape of the mean fore-aft GRF against Winter's"));
  }
}

// Step times: a leg's step is from the other foot's heel strike to its own. Their mean difference
// between the legs, against the mean step time.
void addStepTimeSymmetry(const GaitContext& ctx, const Thresholds& th, Section& s) {
  const auto& hsL = ctx.analysis.getLeg(Side::Left).events.heel_strike;
  const auto& hsR = ctx.analysis.getLeg(Side::Right).events.heel_strike;
  auto meanStep = [](const std::vector<double>& own, const std::vector<double>& other) {
    double sum = 0;
    int n = 0;
    for (double t : own) {
      double prev = -INFINITY;
      for (double o : other)
        if (o < t) prev = std::max(prev, o);
      if (std::isfinite(prev)) {
        sum += t - prev;
        ++n;
      }
    }
    return n ? sum / n : NAN;
  };
  const double right = meanStep(hsR, hsL), left = meanStep(hsL, hsR);
  if (!std::isfinite(right) || !std::isfinite(left)) return;
  s.metrics.push_back({"gait_cycle.right.step_time", right, "s", "mean time from a left heel strike to the next right one"});
  s.metrics.push_back({"gait_cycle.left.step_time", left, "s", "mean time from a right heel strike to the next left one"});
  s.checks.push_back(th.makeCheck("gait_cycle.step_time_asymmetry", "step_time_asymmetry",
                                  100.0 * std::abs(right - left) / (0.5 * (right + left)),
                                  "difference of the legs' mean step times, of their mean"));
}

// ---------------------------------------------------------------------------------------------------
class GaitCycleSuite : public Suite {
 public:
  explicit GaitCycleSuite(std::shared_ptr<const GaitContext> c) : m_ctx(std::move(c)) {}
  std::string getName() const override { return "gait_cycle"; }
  std::string getDescription() const override { return "gait events, strides and the mean gait cycle"; }
  SuiteResult run(const Thresholds& th) const override {
    const GaitContext& ctx = *m_ctx;
    SuiteResult r;
    Section s;
    s.id = "gait_cycle";
    s.title = "Gait events and strides";
    s.citation = ctx.refs->winter.citation;
    s.paragraphs.push_back(fmt::format("Motion: {} ({} samples at {:.1f} Hz, {:.2f} s, body mass {:.2f} kg).",
                                       ctx.trial->name, ctx.trial->getNumSamples(), 1.0 / ctx.trial->getTimeStep(),
                                       ctx.trial->time(ctx.trial->getNumSamples() - 1) - ctx.trial->time(0),
                                       ctx.trial->body_mass));
    for (Side side : kSides) {
      const LegCycles& leg = ctx.analysis.getLeg(side);
      const std::string sn = getSideName(side);
      s.paragraphs.push_back(fmt::format("{} foot: contact from the {}; {} heel strikes, {} toe-offs, {} complete strides.",
                                         sideTitle(side), getContactSourceName(leg.events.source),
                                         leg.events.heel_strike.size(), leg.events.toe_off.size(), leg.strides.size()));
      s.checks.push_back(th.makeCheck("gait_cycle." + sn + ".strides", "min_strides_per_leg",
                                      static_cast<double>(leg.strides.size()),
                                      "complete strides (heel strike, toe-off, heel strike) of the " + sn + " leg"));
      if (leg.strides.empty()) continue;
      double dur = 0, stance = 0;
      for (const Stride& st : leg.strides) { dur += st.getDuration(); stance += st.getStancePercent(); }
      dur /= leg.strides.size();
      stance /= leg.strides.size();
      s.metrics.push_back({"gait_cycle." + sn + ".stride_duration", dur, "s",
                           fmt::format("mean stride duration (Winter: {:.4f} s)", ctx.refs->winter.stride_duration)});
      s.metrics.push_back({"gait_cycle." + sn + ".cadence", 120.0 / dur, "steps/min",
                           fmt::format("cadence from the stride duration (Winter: {:.1f})",
                                       120.0 / ctx.refs->winter.stride_duration)});
      s.metrics.push_back({"gait_cycle." + sn + ".stance", stance, "%",
                           fmt::format("stance phase, heel strike to toe-off (Winter: toe-off at about {:.0f} %)",
                                       ctx.refs->winter.toe_off_pct)});
    }
    if (findCurve(ctx.analysis.getLeg(Side::Right), "grf_y") || findCurve(ctx.analysis.getLeg(Side::Left), "grf_y"))
      s.figures.push_back(makeCycleFigure(ctx, "grf_vertical", "Vertical ground reaction force", "grf_y", 1.0,
                                          "vertical GRF (N/kg)", "Winter 1991"));
    if (findCurve(ctx.analysis.getLeg(Side::Right), "grf_x") || findCurve(ctx.analysis.getLeg(Side::Left), "grf_x"))
      s.figures.push_back(makeCycleFigure(ctx, "grf_fore_aft", "Fore-aft ground reaction force", "grf_x", 1.0,
                                          "fore-aft GRF, + forward (N/kg)", "Winter 1991"));
    addGroundForceChecks(ctx, th, s);
    addStepTimeSymmetry(ctx, th, s);
    const Side csv_side = ctx.analysis.getLeg(Side::Right).strides.empty() &&
                                  !ctx.analysis.getLeg(Side::Left).strides.empty()
                              ? Side::Left
                              : Side::Right;
    r.tables.push_back(makeGaitCycleTable(ctx.analysis.getLeg(csv_side)));
    s.paragraphs.push_back(fmt::format("curves/gait_cycle.csv holds the {} leg's mean cycle in Winter's sign "
                                       "conventions (flexion and dorsiflexion +, extensor and plantarflexor moments +).",
                                       getSideName(csv_side)));
    r.sections.push_back(std::move(s));
    return r;
  }

 private:
  std::shared_ptr<const GaitContext> m_ctx;
};

// ---------------------------------------------------------------------------------------------------
class JointAnglesSuite : public Suite {
 public:
  explicit JointAnglesSuite(std::shared_ptr<const GaitContext> c) : m_ctx(std::move(c)) {}
  std::string getName() const override { return "joint_angles"; }
  std::string getDescription() const override { return "hip, knee and ankle angles against Winter (1991)"; }
  SuiteResult run(const Thresholds& th) const override {
    const GaitContext& ctx = *m_ctx;
    SuiteResult r;
    struct Joint { const char* key; const char* signal; const char* title; const char* label; };
    const Joint joints[] = {{"hip", "hip_flexion", "Hip flexion angle", "hip flexion (deg)"},
                            {"knee", "knee_flexion", "Knee flexion angle", "knee flexion (deg)"},
                            {"ankle", "ankle_dorsiflexion", "Ankle dorsiflexion angle", "ankle dorsiflexion (deg)"}};
    for (const Joint& j : joints) {
      Section s;
      s.id = std::string("joint_angles_") + j.key;
      s.title = j.title;
      s.citation = ctx.refs->winter.citation;
      const CycleCurve& ref = ctx.refs->winter.getCurve(j.signal);
      if (std::string(j.key) == "hip")
        s.paragraphs.push_back("Winter's hip angle is 2-D, the thigh against the trunk line, so a constant offset of "
                               "several degrees against the model's 3-D pelvis frame is expected: the shape is judged "
                               "by the RMSE after removing the mean offset.");
      bool any = false;
      for (Side side : kSides) {
        const LegCycles& leg = ctx.analysis.getLeg(side);
        const std::string sn = getSideName(side);
        const std::string coord = std::string(j.signal) + "_" + getSideSuffix(side);
        if (!ctx.trial->q.count(coord)) {
          s.skipped.push_back(fmt::format("{}: the motion has no coordinate {}", sn, coord));
          continue;
        }
        const CycleCurve* c = findCurve(leg, j.signal);
        if (!c) {
          s.skipped.push_back(fmt::format("{}: no complete stride of the {} leg", sn, sn));
          continue;
        }
        any = true;
        const CurveComparison cc = compareCurves(c->mean, ref.mean, ref.sd);
        const std::string p = "joint_angles." + sn + "." + j.key;
        if (std::string(j.key) == "hip") {
          s.checks.push_back(th.makeCheck(p + "_pearson_r", "hip_angle_pearson_r", cc.pearson_r,
                                          "Pearson r of the mean hip angle with Winter's mean"));
          s.checks.push_back(th.makeCheck(p + "_rmse_offset_removed", "hip_angle_rmse_offset_removed",
                                          cc.rmse_offset_removed * kRadToDeg,
                                          "RMSE against Winter's mean after removing the mean offset"));
          s.checks.push_back(th.makeCheck(p + "_range_error", "hip_angle_range_error",
                                          100.0 * (cc.range - cc.range_reference) / cc.range_reference,
                                          fmt::format("hip range of motion against Winter's {:.1f} deg",
                                                      cc.range_reference * kRadToDeg)));
        } else if (std::string(j.key) == "knee") {
          s.checks.push_back(th.makeCheck(p + "_pearson_r", "knee_angle_pearson_r", cc.pearson_r,
                                          "Pearson r of the mean knee angle with Winter's mean"));
          s.checks.push_back(th.makeCheck(p + "_rmse", "knee_angle_rmse", cc.rmse * kRadToDeg,
                                          "RMSE of the mean knee angle against Winter's mean"));
        } else {
          s.checks.push_back(th.makeCheck(p + "_pearson_r", "ankle_angle_pearson_r", cc.pearson_r,
                                          "Pearson r of the mean ankle angle with Winter's mean"));
        }
        s.metrics.push_back({p + "_rmse", cc.rmse * kRadToDeg, "deg", "RMSE against Winter's mean"});
        s.metrics.push_back({p + "_mean_offset", cc.mean_offset * kRadToDeg, "deg", "mean of (simulated - Winter)"});
        s.metrics.push_back({p + "_rmse_offset_removed", cc.rmse_offset_removed * kRadToDeg, "deg",
                             "RMSE after removing the mean offset"});
        s.metrics.push_back({p + "_pearson_r", cc.pearson_r, "1", "Pearson r with Winter's mean"});
        s.metrics.push_back({p + "_within_1sd", 100 * cc.fraction_within_1sd, "%", "share of the cycle inside Winter's +-1 SD"});
        s.metrics.push_back({p + "_within_2sd", 100 * cc.fraction_within_2sd, "%", "share of the cycle inside Winter's +-2 SD"});
        s.metrics.push_back({p + "_range", cc.range * kRadToDeg, "deg",
                             fmt::format("range of motion (Winter: {:.1f} deg)", cc.range_reference * kRadToDeg)});
        s.metrics.push_back({p + "_peak_max_pct", cc.peak_max_pct, "%",
                             fmt::format("timing of the largest value (Winter: {:.0f} %)", cc.peak_max_pct_reference)});
        s.metrics.push_back({p + "_peak_max_lag", cc.peak_max_lag_pct, "%", "its lag behind Winter's (circular)"});
        s.metrics.push_back({p + "_peak_min_pct", cc.peak_min_pct, "%",
                             fmt::format("timing of the smallest value (Winter: {:.0f} %)", cc.peak_min_pct_reference)});
        s.metrics.push_back({p + "_peak_min_lag", cc.peak_min_lag_pct, "%", "its lag behind Winter's (circular)"});
      }
      if (any)
        s.figures.push_back(makeCycleFigure(ctx, std::string("angle_") + j.key, std::string(j.title) + " over the gait cycle",
                                            j.signal, kRadToDeg, j.label, "Winter 1991"));
      r.sections.push_back(std::move(s));
    }
    return r;
  }

 private:
  std::shared_ptr<const GaitContext> m_ctx;
};

// ---------------------------------------------------------------------------------------------------
class HipLoopSuite : public Suite {
 public:
  explicit HipLoopSuite(std::shared_ptr<const GaitContext> c) : m_ctx(std::move(c)) {}
  std::string getName() const override { return "hip_loop"; }
  std::string getDescription() const override { return "hip moment against hip angle over a stride"; }
  SuiteResult run(const Thresholds& th) const override {
    const GaitContext& ctx = *m_ctx;
    SuiteResult r;
    Section s;
    s.id = "hip_loop";
    s.title = "Hip torque loop";
    s.citation = ctx.refs->winter.citation;
    s.paragraphs.push_back(
        "Hip moment against hip angle over the mean stride, drawn as Winter does: x = hip flexion (flexion +), y = hip "
        "extensor moment (internal, extensor +). The net work W = closed integral of tau d(theta) (tau the model's "
        "flexor-positive generalized force) equals the signed area of this loop: W > 0 (counter-clockwise) means the "
        "hip generates net energy over the stride.");
    const CycleCurve& ra = ctx.refs->winter.getCurve("hip_flexion");
    const CycleCurve& rm = ctx.refs->winter.getCurve("hip_flexion_moment");
    const HipLoop ref = calcHipLoop(ra.mean, rm.mean);
    s.metrics.push_back({"hip_loop.winter.net_work", ref.net_work, "J/kg",
                         std::string("Winter's net hip work per stride, ") + getLoopDirectionName(ref.direction)});
    s.metrics.push_back({"hip_loop.winter.angle_range", ref.angle_range * kRadToDeg, "deg", "Winter's hip angle range"});
    s.metrics.push_back({"hip_loop.winter.moment_range", ref.moment_range, "N*m/kg", "Winter's hip moment range"});
    Figure f;
    f.stem = "hip_loop";
    f.title = "Hip moment-angle loop";
    f.data.push_back({"ref", {"hip_flexion_deg", "hip_extensor_moment_Nm_per_kg"}, {toStd(ra.mean * kRadToDeg), toStd(-rm.mean)}});
    std::string plot = std::string(kLineStyles) +
                       "set xlabel 'hip flexion (deg)'\nset ylabel 'hip extensor moment (N*m/kg)'\n"
                       "plot $ref every ::0::0 using 1:2 with points pt 7 ps 1.5 lc rgb '#1f4e9c' title 'heel strike'";
    bool any = false;
    for (Side side : kSides) {
      const LegCycles& leg = ctx.analysis.getLeg(side);
      const std::string sn = getSideName(side);
      const std::string coord = std::string("hip_flexion_") + getSideSuffix(side);
      if (!ctx.trial->q.count(coord) || !ctx.trial->tau.count(coord)) {
        s.skipped.push_back(fmt::format("{}: the motion has no hip angle and moment {} (angle and tau_{})", sn, coord, coord));
        continue;
      }
      const CycleCurve* a = findCurve(leg, "hip_flexion");
      const CycleCurve* m = findCurve(leg, "hip_flexion_moment");
      if (!a || !m) {
        s.skipped.push_back(fmt::format("{}: no complete stride of the {} leg", sn, sn));
        continue;
      }
      any = true;
      const HipLoop h = calcHipLoop(a->mean, m->mean);
      const std::string p = "hip_loop." + sn;
      s.checks.push_back(th.makeCheck(p + ".moment_range_error", "hip_moment_range_error",
                                      100.0 * (h.moment_range - ref.moment_range) / ref.moment_range,
                                      fmt::format("hip moment range against Winter's {:.3f} N*m/kg", ref.moment_range)));
      s.checks.push_back(th.makeBoolCheck(p + ".direction_matches", "hip_loop_direction_matches",
                                          h.direction == ref.direction,
                                          fmt::format("loop runs {} (Winter: {})", getLoopDirectionName(h.direction),
                                                      getLoopDirectionName(ref.direction))));
      s.metrics.push_back({p + ".net_work", h.net_work, "J/kg", std::string("net hip work per stride, ") +
                                                                    getLoopDirectionName(h.direction)});
      s.metrics.push_back({p + ".angle_range", h.angle_range * kRadToDeg, "deg", "hip angle range"});
      s.metrics.push_back({p + ".moment_range", h.moment_range, "N*m/kg", "hip moment range"});
      const std::string bn = std::string("sim_") + getSideSuffix(side);
      f.data.push_back({bn, {"hip_flexion_deg", "hip_extensor_moment_Nm_per_kg"}, {toStd(a->mean * kRadToDeg), toStd(-m->mean)}});
      plot += fmt::format(", ${} using 1:2 with lines ls {} title 'motion, {} leg', ${} every ::0::0 using 1:2 with "
                          "points pt 7 ps 1.5 lc rgb '{}' notitle",
                          bn, side == Side::Right ? 2 : 3, sn, bn, side == Side::Right ? "#c0392b" : "#e67e22");
    }
    plot += ", $ref using 1:2 with lines ls 1 title 'Winter 1991'";
    f.gnuplot = plot;
    f.caption = "Mean stride of each leg; the dot marks heel strike (0 %).";
    if (any) s.figures.push_back(f);
    r.sections.push_back(std::move(s));
    return r;
  }

 private:
  std::shared_ptr<const GaitContext> m_ctx;
};

// ---------------------------------------------------------------------------------------------------
class JointMomentsSuite : public Suite {
 public:
  explicit JointMomentsSuite(std::shared_ptr<const GaitContext> c) : m_ctx(std::move(c)) {}
  std::string getName() const override { return "joint_moments"; }
  std::string getDescription() const override {
    return "joint moments against Winter (1991) and the inverse-dynamics residual at the pelvis";
  }
  SuiteResult run(const Thresholds&) const override {
    const GaitContext& ctx = *m_ctx;
    SuiteResult r;
    Section s;
    s.id = "joint_moments";
    s.title = "Joint moments";
    s.citation = ctx.refs->winter.citation;
    s.paragraphs.push_back("Net joint moments per kg in Winter's convention (internal; hip and knee extensor +, ankle "
                           "plantarflexor +), i.e. minus the model's generalized forces. Winter gives no SD for moments. "
                           "The ankle value at 94 % (a transcription error) is interpolated. Informational: no thresholds.");
    struct Joint { const char* key; const char* signal; const char* label; };
    const Joint joints[] = {{"hip", "hip_flexion_moment", "hip extensor moment (N*m/kg)"},
                            {"knee", "knee_flexion_moment", "knee extensor moment (N*m/kg)"},
                            {"ankle", "ankle_dorsiflexion_moment", "ankle plantarflexor moment (N*m/kg)"}};
    for (const Joint& j : joints) {
      bool any = false;
      const CycleCurve& ref = ctx.refs->winter.getCurve(j.signal);
      for (Side side : kSides) {
        const CycleCurve* c = findCurve(ctx.analysis.getLeg(side), j.signal);
        if (!c) continue;
        any = true;
        const CurveComparison cc = compareCurves(c->mean, ref.mean, Eigen::VectorXd());
        const std::string p = std::string("joint_moments.") + getSideName(side) + "." + j.key;
        s.metrics.push_back({p + "_rmse", cc.rmse, "N*m/kg", "RMSE against Winter's mean"});
        s.metrics.push_back({p + "_pearson_r", cc.pearson_r, "1", "Pearson r with Winter's mean"});
        s.metrics.push_back({p + "_range", cc.range, "N*m/kg",
                             fmt::format("range (Winter: {:.3f} N*m/kg)", cc.range_reference)});
      }
      if (any)
        s.figures.push_back(makeCycleFigure(ctx, std::string("moment_") + j.key,
                                            std::string(1, static_cast<char>(std::toupper(j.key[0]))) + (j.key + 1) +
                                                " moment over the gait cycle",
                                            j.signal, -1.0, j.label, "Winter 1991"));
      else
        s.skipped.push_back(fmt::format("{} moment: the motion has no generalized forces tau_{}_l/_r or no strides",
                                        j.key, std::string(j.signal).substr(0, std::string(j.signal).size() - 7)));
    }
    r.sections.push_back(std::move(s));

    Section res;
    res.id = "pelvis_residual";
    res.title = "Inverse-dynamics residual at the pelvis";
    res.paragraphs.push_back("The force and moment that inverse dynamics needs at the pelvis's free joint to reproduce "
                             "the motion with the recorded ground reactions: zero for a motion that the model's joints "
                             "and contacts can produce. Informational: no thresholds.");
    const GaitTrial& t = *ctx.trial;
    if (t.F_GPelvisResidual.cols() == t.getNumSamples() && t.M_GPelvisResidual.cols() == t.getNumSamples()) {
      const Eigen::VectorXd fn = t.F_GPelvisResidual.colwise().norm().transpose();
      const Eigen::VectorXd mn = t.M_GPelvisResidual.colwise().norm().transpose();
      const double bw = t.body_mass * kGravity;
      const double frms = std::sqrt(fn.squaredNorm() / fn.size()), mrms = std::sqrt(mn.squaredNorm() / mn.size());
      res.metrics.push_back({"pelvis_residual.force_rms", frms, "N", "RMS of |F| over the motion"});
      res.metrics.push_back({"pelvis_residual.force_max", fn.maxCoeff(), "N", "largest |F|"});
      res.metrics.push_back({"pelvis_residual.force_rms_bw", 100 * frms / bw, "%", "RMS of |F| in % of body weight"});
      res.metrics.push_back({"pelvis_residual.moment_rms", mrms, "N*m", "RMS of |M| about the pelvis origin"});
      res.metrics.push_back({"pelvis_residual.moment_max", mn.maxCoeff(), "N*m", "largest |M|"});
      Figure f;
      f.stem = "pelvis_residual";
      f.title = "Pelvis residual force and moment";
      f.data.push_back({"res", {"time_s", "force_N", "moment_Nm"}, {toStd(t.time), toStd(fn), toStd(mn)}});
      f.gnuplot = std::string(kLineStyles) + "set xlabel 'time (s)'\nset ylabel '|F| (N)'\nset y2label '|M| (N*m)'\n"
                  "set y2tics\nset ytics nomirror\nplot $res using 1:2 with lines ls 2 title '|F|', $res using 1:3 axes "
                  "x1y2 with lines ls 4 title '|M|'";
      f.caption = "Magnitudes of the residual force and moment, in G.";
      res.figures.push_back(f);
    } else {
      res.skipped.push_back("the motion has no F_GPelvisResidual / M_GPelvisResidual (inverse dynamics not run)");
    }
    r.sections.push_back(std::move(res));
    return r;
  }

 private:
  std::shared_ptr<const GaitContext> m_ctx;
};

// ---------------------------------------------------------------------------------------------------
class FootPlacementSuite : public Suite {
 public:
  explicit FootPlacementSuite(std::shared_ptr<const GaitContext> c) : m_ctx(std::move(c)) {}
  std::string getName() const override { return "foot_placement"; }
  std::string getDescription() const override {
    return "foot placement after a push against the Wang-type model and Hof's XcoM rule";
  }
  SuiteResult run(const Thresholds& th) const override {
    const GaitContext& ctx = *m_ctx;
    const GaitTrial& t = *ctx.trial;
    const FootPlacementModel& model = ctx.refs->foot_placement;
    SuiteResult r;
    Section s;
    s.id = "foot_placement";
    s.title = "Foot placement after a push";
    s.citation = ctx.refs->foot_placement_citation;
    s.paragraphs.push_back(
        "The next foot position (landing of the swing foot relative to the stance foot; fore-aft x, lateral z) that two "
        "references predict from the state of the body, against the simulated one. Wang-type model: u = u0 + K (s - s0), "
        "s = COM position and velocity relative to the stance foot at mid-stance, K fitted per stance leg on the Moore "
        "(2015) trial. Hof's rule: u = XcoM + b at the landing, XcoM = x + v / omega0, omega0 = sqrt(g / l). u0, s0 and b "
        "are this motion's own unperturbed steps (before the first push). The published Wang & Srinivasan (2014) gain "
        "matrix is not on hand; these fitted models stand in for it.");
    const int n = t.getNumSamples();
    FootPlacementOptions fo = ctx.options.foot_placement;
    fo.events = ctx.options.events;
    fo.mid_stance_fraction = model.mid_stance_fraction;
    auto hasPoint = [&](BodyPoint b) {
      return b == BodyPoint::Com ? t.p_GCom.cols() == n && t.v_GCom.cols() == n
                                 : t.p_GPelvis.cols() == n && t.v_GPelvis.cols() == n;
    };
    // The model's body point if recorded, else the other one (the pelvis moves with the COM to first order).
    fo.body_point = model.body_point;
    const BodyPoint other = model.body_point == BodyPoint::Com ? BodyPoint::Pelvis : BodyPoint::Com;
    if (!hasPoint(model.body_point) && hasPoint(other)) {
      fo.body_point = other;
      s.paragraphs.push_back(fmt::format("The motion has no {} state: the {} state is used with gains fitted on the {}.",
                                         getBodyPointName(model.body_point), getBodyPointName(other),
                                         getBodyPointName(model.body_point)));
    }
    std::string missing;
    if (!hasPoint(fo.body_point)) missing = "p_GCom / v_GCom (or p_GPelvis / v_GPelvis)";
    for (Side sd : kSides)
      if (t.getFoot(sd).p_GHeel.cols() != n) missing += std::string(missing.empty() ? "" : ", ") + "p_GHeel_" + getSideSuffix(sd);
    if (!missing.empty()) {
      s.skipped.push_back("the motion has no " + missing);
      r.sections.push_back(std::move(s));
      return r;
    }
    const std::vector<Step> steps = extractSteps(t, fo);
    const std::vector<PushEvent> pushes = detectPushes(t, ctx.options.push_threshold);
    s.metrics.push_back({"foot_placement.steps", static_cast<double>(steps.size()), "1", "steps found in the motion"});
    s.metrics.push_back({"foot_placement.pushes", static_cast<double>(pushes.size()), "1",
                         fmt::format("pushes found in F_GPush (|F| > {:g} N)", ctx.options.push_threshold)});
    std::vector<FootPlacementPrediction> preds;
    std::vector<double> push_of_pred;
    if (pushes.empty()) {
      preds = predictFootPlacement(model, steps, steps);
      s.skipped.push_back("no push in this motion: the after-push checks are not evaluated; every step is predicted "
                          "from the motion's mean step instead (informational)");
      if (!preds.empty()) {
        double ew = 0, eh = 0;
        for (const auto& q : preds) { ew += q.error_wang * q.error_wang; eh += q.error_hof * q.error_hof; }
        s.metrics.push_back({"foot_placement.all_steps_wang_rms_error", 100 * std::sqrt(ew / preds.size()), "cm",
                             "RMS error of the Wang-type prediction over all steps"});
        s.metrics.push_back({"foot_placement.all_steps_hof_rms_error", 100 * std::sqrt(eh / preds.size()), "cm",
                             "RMS error of Hof's prediction over all steps"});
      }
    } else {
      std::vector<Step> nominal, targets;
      for (const Step& st : steps) if (st.t_landing < pushes.front().t_start) nominal.push_back(st);
      double max_w = 0, max_h = 0;
      bool all_found = true;
      for (std::size_t k = 0; k < pushes.size(); ++k) {
        const PushEvent& pe = pushes[k];
        const Step* resp = nullptr;
        for (const Step& st : steps)
          if (st.t_mid_stance >= pe.t_end) { resp = &st; break; }
        const std::string pp = fmt::format("foot_placement.push{}", k + 1);
        if (!resp) {
          all_found = false;
          s.paragraphs.push_back(fmt::format("Push {} ({:.3f}-{:.3f} s): no step has its mid-stance after the push.",
                                             k + 1, pe.t_start, pe.t_end));
          continue;
        }
        const FootPlacementPrediction q = predictFootPlacement(model, nominal, {*resp}).front();
        preds.push_back(q);
        push_of_pred.push_back(static_cast<double>(k + 1));
        max_w = std::max(max_w, q.error_wang);
        max_h = std::max(max_h, q.error_hof);
        s.paragraphs.push_back(fmt::format(
            "Push {}: {:.3f}-{:.3f} s, peak force ({:.0f}, {:.0f}, {:.0f}) N in G, impulse {:.1f} N*s. Response step: "
            "{} foot in stance, landing at {:.3f} s.{}",
            k + 1, pe.t_start, pe.t_end, pe.peak_F_G.x(), pe.peak_F_G.y(), pe.peak_F_G.z(), pe.impulse,
            getSideName(resp->stance), resp->t_landing,
            q.nominal_from_reference ? " No unperturbed step of this stance leg before the push: the human means of the "
                                       "fit were used as the nominal step."
                                     : ""));
        s.metrics.push_back({pp + ".simulated_x", 100 * q.step.foot.x(), "cm", "simulated landing, fore-aft"});
        s.metrics.push_back({pp + ".simulated_z", 100 * q.step.foot.y(), "cm", "simulated landing, lateral (+ right)"});
        s.metrics.push_back({pp + ".wang_error", 100 * q.error_wang, "cm", "|Wang-type prediction - simulated|"});
        s.metrics.push_back({pp + ".hof_error", 100 * q.error_hof, "cm", "|Hof prediction - simulated|"});
      }
      const double nan = std::numeric_limits<double>::quiet_NaN();
      s.checks.push_back(th.makeCheck("foot_placement.wang_max_error", "foot_placement_error_wang",
                                      all_found ? 100 * max_w : nan,
                                      "largest horizontal error of the next foot position after a push, Wang-type model"));
      s.checks.push_back(th.makeCheck("foot_placement.hof_max_error", "foot_placement_error_hof",
                                      all_found ? 100 * max_h : nan,
                                      "largest horizontal error of the next foot position after a push, Hof's rule"));
    }
    if (!preds.empty()) {
      for (int axis = 0; axis < 2; ++axis) {
        Figure f;
        f.stem = axis == 0 ? "foot_placement_fore_aft" : "foot_placement_lateral";
        f.title = axis == 0 ? "Next foot position, fore-aft" : "Next foot position, lateral";
        std::vector<double> tl, sim, wang, hof;
        for (const auto& q : preds) {
          tl.push_back(q.step.t_landing);
          // Deviations from the nominal step: the absolute step width would hide them.
          sim.push_back(100 * (q.step.foot(axis) - q.nominal_foot(axis)));
          wang.push_back(100 * (q.predicted_wang(axis) - q.nominal_foot(axis)));
          hof.push_back(100 * (q.predicted_hof(axis) - q.nominal_foot(axis)));
        }
        f.data.push_back({"fp", {"t_landing_s", "motion_dev_cm", "wang_dev_cm", "hof_dev_cm"}, {tl, sim, wang, hof}});
        f.gnuplot = std::string(kLineStyles) + "set xlabel 'landing time (s)'\nset ylabel '" +
                    (axis == 0 ? "fore-aft deviation from the nominal step (cm)" : "lateral deviation from the nominal step, + right (cm)") +
                    "'\nplot $fp using 1:2 with points pt 7 ps 1.4 lc rgb '#c0392b' title 'this motion', "
                    "$fp using 1:3 with points pt 6 ps 1.8 lc rgb '#1f4e9c' title 'Wang-type model (Moore 2015 fit)', "
                    "$fp using 1:4 with points pt 4 ps 1.8 lc rgb '#27ae60' title 'Hof XcoM rule'";
        f.caption = std::string("Landing position of the swing foot relative to the stance foot, minus the nominal "
                                "(mean unperturbed) step of the same stance leg. ") +
                    (pushes.empty() ? "Every step of the motion, predicted from its mean step."
                                    : "The first step after each push whose mid-stance follows the push.");
        s.figures.push_back(f);
      }
    }
    addOwnStrategy(model, steps, s);
    for (Side sd : kSides) {
      const StanceFit& sf = model.getStance(sd);
      s.metrics.push_back({fmt::format("foot_placement.model.{}_stance.lateral_r_squared", getSideName(sd)),
                           sf.lateral.r_squared, "1", fmt::format("R^2 of the lateral fit (N = {})", sf.lateral.n)});
      s.metrics.push_back({fmt::format("foot_placement.model.{}_stance.fore_aft_r_squared", getSideName(sd)),
                           sf.fore_aft.r_squared, "1", fmt::format("R^2 of the fore-aft fit (N = {})", sf.fore_aft.n)});
    }
    r.sections.push_back(std::move(s));
    return r;
  }

 private:
  // The motion's own foot-placement strategy beside the human fit's. Where the after-push checks fail
  // this says why: a walker whose step length follows its COM speed far more steeply than a person's
  // cannot land where the human gains put it, however its nominal step is chosen.
  static void addOwnStrategy(const FootPlacementModel& human, const std::vector<Step>& steps, Section& s) {
    constexpr int kMinStepsPerLeg = 12;  // 3 per fitted gain
    FootPlacementModel own;
    std::vector<StrategyGain> gains;
    try {
      gains = compareFootPlacementStrategy(human, steps, kMinStepsPerLeg, &own);
    } catch (const InputError& e) {
      s.paragraphs.push_back(std::string("The motion's own foot-placement gains are not fitted: ") + e.what() + ".");
      return;
    }
    s.paragraphs.push_back(
        "The motion's own strategy (foot_placement.own.*): the Wang-type model fitted on all of this motion's steps, "
        "pushed ones included, beside the human fit's gains. A fore-aft gain on v_x several times the human's means "
        "that the step length follows the COM speed at mid-stance, as in a gait that keeps its step timing.");
    for (const StrategyGain& g : gains)
      s.metrics.push_back({fmt::format("foot_placement.own.{}_stance.{}", getSideName(g.stance), g.name), g.own, g.unit,
                           fmt::format("{}, fitted on this motion's {} steps (human fit: {:.3g})", g.description, g.n,
                                       g.reference)});
    for (Side sd : kSides) {
      const std::string pre = fmt::format("foot_placement.own.{}_stance.", getSideName(sd));
      const StanceFit& mine = own.getStance(sd);
      const StanceFit& theirs = human.getStance(sd);
      s.metrics.push_back({pre + "fore_aft_r_squared", mine.fore_aft.r_squared, "1",
                           fmt::format("R^2 of the fore-aft fit on this motion (human fit: {:.3f})",
                                       theirs.fore_aft.r_squared)});
      s.metrics.push_back({pre + "lateral_r_squared", mine.lateral.r_squared, "1",
                           fmt::format("R^2 of the lateral fit on this motion (human fit: {:.3f})",
                                       theirs.lateral.r_squared)});
    }
  }

  std::shared_ptr<const GaitContext> m_ctx;
};

}  // namespace

ReferenceSet loadReferenceSet(const std::filesystem::path& dir) {
  ReferenceSet r;
  r.winter = loadWinterReference(dir / "winter1991_normal_cadence.csv");
  const auto fp = dir / "foot_placement_moore2015.json";
  r.foot_placement = readFootPlacementModelJson(fp);
  const auto& m = r.foot_placement.metadata;
  if (m.contains("citation") && m["citation"].is_string()) r.foot_placement_citation = m["citation"].get<std::string>();
  if (m.contains("doi") && m["doi"].is_string()) r.foot_placement_citation += " doi:" + m["doi"].get<std::string>();
  r.foot_placement_citation +=
      " Model forms: Wang Y, Srinivasan M (2014) Biol Lett 10:20140405; Hof AL (2008) Hum Mov Sci 27:112-125.";
  return r;
}

OutputTable makeGaitCycleTable(const LegCycles& leg) {
  OutputTable t;
  t.relative_path = "curves/gait_cycle.csv";
  t.columns.push_back("pct");
  t.values.push_back(pctAxis());
  struct Col { const char* name; const char* signal; double scale; };
  // Winter's conventions: angles as the model's; moments are minus the model's generalized forces.
  const Col cols[] = {{"hip_flexion_deg", "hip_flexion", kRadToDeg},
                      {"knee_flexion_deg", "knee_flexion", kRadToDeg},
                      {"ankle_dorsiflexion_deg", "ankle_dorsiflexion", kRadToDeg},
                      {"hip_moment_Nm_per_kg", "hip_flexion_moment", -1.0},
                      {"knee_moment_Nm_per_kg", "knee_flexion_moment", -1.0},
                      {"ankle_moment_Nm_per_kg", "ankle_dorsiflexion_moment", -1.0}};
  for (const Col& c : cols) {
    const CycleCurve* cc = findCurve(leg, c.signal);
    t.columns.push_back(c.name);
    t.values.push_back(cc ? toStd(cc->mean * c.scale) : nanVector(kCyclePoints));
    t.columns.push_back(std::string(c.name) + "_sd");
    t.values.push_back(cc ? toStd(cc->sd * std::abs(c.scale)) : nanVector(kCyclePoints));
  }
  return t;
}

std::vector<std::shared_ptr<const Suite>> makeGaitSuites(std::shared_ptr<const GaitTrial> trial,
                                                         std::shared_ptr<const ReferenceSet> refs,
                                                         const GaitSuiteOptions& options) {
  EXOGUARD_VALIDATION_DEMAND(trial && refs);
  checkGaitTrial(*trial, trial->name.empty() ? "motion" : trial->name);
  auto ctx = std::make_shared<GaitContext>();
  ctx->trial = trial;
  ctx->refs = refs;
  ctx->options = options;
  ctx->analysis = analyzeGaitCycles(*trial, options.events);
  return {std::make_shared<GaitCycleSuite>(ctx), std::make_shared<JointAnglesSuite>(ctx),
          std::make_shared<HipLoopSuite>(ctx), std::make_shared<JointMomentsSuite>(ctx),
          std::make_shared<FootPlacementSuite>(ctx)};
}

int validateGaitTrial(const GaitTrial& trial, const ValidateOptions& options, std::ostream& out, std::ostream& err,
                      const std::vector<std::shared_ptr<const Suite>>& extra) {
  try {
    auto refs = std::make_shared<const ReferenceSet>(loadReferenceSet());
    auto suites = makeGaitSuites(std::make_shared<const GaitTrial>(trial), refs);
    suites.insert(suites.end(), extra.begin(), extra.end());
    ValidateOptions o = options;
    if (o.motion.empty()) o.motion = trial.name;
    return runValidation(o, suites, out, err);
  } catch (const InputError& e) {
    err << "exoguard validate: error: " << e.what() << '\n';
    return 2;
  }
}

int validateMotionFile(const std::filesystem::path& motion_csv, const ValidateOptions& options, std::ostream& out,
                       std::ostream& err) {
  GaitTrial trial;
  try {
    trial = readGaitTrialCsv(motion_csv);
  } catch (const InputError& e) {
    err << "exoguard validate: error: " << e.what() << '\n';
    return 2;
  }
  ValidateOptions o = options;
  if (o.motion.empty()) o.motion = motion_csv.string() + " (" + trial.name + ")";
  return validateGaitTrial(trial, o, out, err);
}

}  // namespace exoguard::validation
