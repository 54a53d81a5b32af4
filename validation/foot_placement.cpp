#include "validation/foot_placement.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <fstream>

#include "validation/errors.h"

namespace exoguard::validation {

const char* getBodyPointName(BodyPoint b) { return b == BodyPoint::Com ? "com" : "pelvis"; }

double FootPlacementModel::getOmega0() const { return std::sqrt(kGravity / leg_length); }

namespace {

const Eigen::Matrix3Xd& bodyPosition(const GaitTrial& t, BodyPoint b) {
  return b == BodyPoint::Com ? t.p_GCom : t.p_GPelvis;
}
const Eigen::Matrix3Xd& bodyVelocity(const GaitTrial& t, BodyPoint b) {
  return b == BodyPoint::Com ? t.v_GCom : t.v_GPelvis;
}

Eigen::Vector3d interp3(const Eigen::VectorXd& t, const Eigen::Matrix3Xd& m, double tq) {
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) out(k) = interpolateUniform(t, m.row(k).transpose(), tq);
  return out;
}

void requireField(const Eigen::Matrix3Xd& m, int n, const std::string& trial, const std::string& field,
                  const std::string& why) {
  if (m.cols() != n)
    throw InputError(fmt::format("{}: field {} is not recorded; {} needs it", trial, field, why));
}

}  // namespace

double calcMeanBodyPointHeight(const GaitTrial& trial, BodyPoint b) {
  const Eigen::Matrix3Xd& p = bodyPosition(trial, b);
  requireField(p, trial.getNumSamples(), trial.name, b == BodyPoint::Com ? "p_GCom" : "p_GPelvis",
               "the pendulum length of the XcoM");
  return p.row(1).mean();
}

void setXcomForLegLength(std::vector<Step>& steps, double leg_length) {
  if (!(leg_length > 0))
    throw InputError(fmt::format("foot placement: leg length {} m, expected > 0 m", leg_length));
  const double w0 = std::sqrt(kGravity / leg_length);
  for (Step& s : steps) s.xcom_landing = s.state_landing.head<2>() + s.state_landing.tail<2>() / w0;
}

std::vector<Step> extractSteps(const GaitTrial& trial, const FootPlacementOptions& o) {
  if (!(o.mid_stance_fraction > 0 && o.mid_stance_fraction < 1))
    throw InputError(fmt::format("FootPlacementOptions.mid_stance_fraction: {}, expected in (0, 1)",
                                 o.mid_stance_fraction));
  const int n = trial.getNumSamples();
  const std::string why = "foot placement";
  const char* bp = o.body_point == BodyPoint::Com ? "p_GCom" : "p_GPelvis";
  const char* bv = o.body_point == BodyPoint::Com ? "v_GCom" : "v_GPelvis";
  requireField(bodyPosition(trial, o.body_point), n, trial.name, bp, why);
  requireField(bodyVelocity(trial, o.body_point), n, trial.name, bv, why);
  for (Side s : kSides)
    requireField(trial.getFoot(s).p_GHeel, n, trial.name, std::string("p_GHeel_") + getSideSuffix(s), why);
  const double l = o.leg_length > 0 ? o.leg_length : calcMeanBodyPointHeight(trial, o.body_point);
  const double h = trial.getTimeStep();
  const std::array<FootEvents, 2> ev{detectFootEvents(trial, Side::Left, o.events),
                                     detectFootEvents(trial, Side::Right, o.events)};
  std::vector<Step> steps;
  for (Side sw : kSides) {
    const Side st = getOtherSide(sw);
    const FootEvents& es = ev[toIndex(st)];
    const FootEvents& ew = ev[toIndex(sw)];
    for (double t1 : ew.heel_strike) {
      // The stance foot's last heel strike and the swing foot's last toe-off before this landing.
      double t0 = -INFINITY, tto = -INFINITY, tprev = -INFINITY;
      for (double x : es.heel_strike) if (x < t1) t0 = std::max(t0, x);
      for (double x : ew.toe_off) if (x < t1) tto = std::max(tto, x);
      for (double x : ew.heel_strike) if (x < t1) tprev = std::max(tprev, x);
      if (!std::isfinite(t0) || !std::isfinite(tto) || tto <= t0 || t0 <= tprev) continue;
      if (t1 - t0 > o.events.max_stride_duration) continue;
      Step s;
      s.stance = st;
      s.t_stance_heel_strike = t0;
      s.t_swing_toe_off = tto;
      s.t_landing = t1;
      s.t_mid_stance = tto + o.mid_stance_fraction * (t1 - tto);
      const Eigen::Matrix3Xd& heel_st = trial.getFoot(st).p_GHeel;
      const double tm = s.t_mid_stance;
      if (tm - h < trial.time(0) || tm + h > trial.time(n - 1)) continue;
      const Eigen::Vector3d foot_m = interp3(trial.time, heel_st, tm);
      const Eigen::Vector3d foot_v = (interp3(trial.time, heel_st, tm + h) - interp3(trial.time, heel_st, tm - h)) / (2 * h);
      auto stateAt = [&](double tq) {
        const Eigen::Vector3d foot = foot_m + foot_v * (tq - tm);
        const Eigen::Vector3d p = interp3(trial.time, bodyPosition(trial, o.body_point), tq) - foot;
        const Eigen::Vector3d v = interp3(trial.time, bodyVelocity(trial, o.body_point), tq) - foot_v;
        return Eigen::Vector4d(p.x(), p.z(), v.x(), v.z());
      };
      s.state_mid = stateAt(tm);
      s.state_landing = stateAt(t1);
      const Eigen::Vector3d foot_st_1 = foot_m + foot_v * (t1 - tm);
      const Eigen::Vector3d foot_sw_1 = interp3(trial.time, trial.getFoot(sw).p_GHeel, t1);
      s.foot = Eigen::Vector2d(foot_sw_1.x() - foot_st_1.x(), foot_sw_1.z() - foot_st_1.z());
      steps.push_back(s);
    }
  }
  std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.t_landing < b.t_landing; });
  setXcomForLegLength(steps, l);
  return steps;
}

LinearFit fitLinear(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const int n = static_cast<int>(x.rows()), p = static_cast<int>(x.cols());
  EXOGUARD_VALIDATION_DEMAND(y.size() == n);
  if (n <= p + 1)
    throw InputError(fmt::format("linear fit: {} samples for {} inputs, expected more than {}", n, p, p + 1));
  LinearFit f;
  f.n = n;
  f.mean_input = x.colwise().mean().transpose();
  f.mean_output = y.mean();
  const Eigen::MatrixXd xc = x.rowwise() - f.mean_input.transpose();
  const Eigen::VectorXd yc = y.array() - f.mean_output;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(xc);
  if (qr.rank() < p)
    throw InputError(fmt::format("linear fit: the {} de-meaned inputs have rank {} over {} samples (an input is "
                                 "constant or a combination of others)",
                                 p, static_cast<int>(qr.rank()), n));
  f.gains = qr.solve(yc);
  const double ss_res = (yc - xc * f.gains).squaredNorm();
  const double ss_tot = yc.squaredNorm();
  f.r_squared = ss_tot > 0 ? 1.0 - ss_res / ss_tot : NAN;
  f.residual_sd = std::sqrt(ss_res / (n - p - 1));
  return f;
}

FootPlacementModel fitFootPlacement(const std::vector<Step>& steps, double leg_length, const FootPlacementOptions& o) {
  FootPlacementModel m;
  m.body_point = o.body_point;
  m.mid_stance_fraction = o.mid_stance_fraction;
  m.leg_length = leg_length;
  if (!(leg_length > 0)) throw InputError(fmt::format("foot placement fit: leg length {} m, expected > 0", leg_length));
  for (Side st : kSides) {
    std::vector<const Step*> sel;
    for (const Step& s : steps) if (s.stance == st) sel.push_back(&s);
    const int n = static_cast<int>(sel.size());
    if (n <= 5)
      throw InputError(fmt::format("foot placement fit: {} steps with the {} foot in stance, expected more than 5",
                                   n, getSideName(st)));
    Eigen::MatrixXd x(n, 4);
    Eigen::VectorXd ux(n), uz(n);
    Eigen::MatrixXd dh(n, 2);
    for (int i = 0; i < n; ++i) {
      x.row(i) = sel[i]->state_mid.transpose();
      ux(i) = sel[i]->foot.x();
      uz(i) = sel[i]->foot.y();
      dh.row(i) = (sel[i]->foot - sel[i]->xcom_landing).transpose();
    }
    StanceFit& sf = m.stance[toIndex(st)];
    sf.fore_aft = fitLinear(x, ux);
    sf.lateral = fitLinear(x, uz);
    sf.hof.n = n;
    sf.hof.offset = dh.colwise().mean().transpose();
    for (int k = 0; k < 2; ++k)
      sf.hof.sd(k) = std::sqrt((dh.col(k).array() - sf.hof.offset(k)).square().sum() / (n - 1));
  }
  return m;
}

FootPlacementModel fitFootPlacementOnTrial(const GaitTrial& trial, const FootPlacementOptions& options) {
  FootPlacementOptions o = options;
  if (!(o.leg_length > 0)) o.leg_length = calcMeanBodyPointHeight(trial, o.body_point);
  return fitFootPlacement(extractSteps(trial, o), o.leg_length, o);
}

namespace {

nlohmann::json fitToJson(const LinearFit& f, const char* out_unit) {
  return {{"gains", std::vector<double>(f.gains.data(), f.gains.data() + f.gains.size())},
          {"gain_units", {"1", "1", "s", "s"}},
          {"mean_input", std::vector<double>(f.mean_input.data(), f.mean_input.data() + f.mean_input.size())},
          {"mean_output", f.mean_output},
          {"output_unit", out_unit},
          {"r_squared", f.r_squared},
          {"residual_sd", f.residual_sd},
          {"n", f.n}};
}

LinearFit fitFromJson(const nlohmann::json& j) {
  LinearFit f;
  const auto g = j.at("gains").get<std::vector<double>>();
  const auto mi = j.at("mean_input").get<std::vector<double>>();
  if (g.size() != 4 || mi.size() != 4) throw std::runtime_error("gains and mean_input need 4 values");
  f.gains = Eigen::Map<const Eigen::VectorXd>(g.data(), 4);
  f.mean_input = Eigen::Map<const Eigen::VectorXd>(mi.data(), 4);
  f.mean_output = j.at("mean_output").get<double>();
  f.r_squared = j.at("r_squared").get<double>();
  f.residual_sd = j.at("residual_sd").get<double>();
  f.n = j.at("n").get<int>();
  return f;
}

}  // namespace

void writeFootPlacementModelJson(const FootPlacementModel& m, const std::filesystem::path& path) {
  nlohmann::ordered_json j;
  j["format"] = "exoguard foot placement model 1";
  j["metadata"] = m.metadata;
  j["body_point"] = getBodyPointName(m.body_point);
  j["inputs"] = {"p_x (m): body point fore-aft from the stance foot at mid-stance",
                 "p_z (m): body point lateral (+ right) from the stance foot at mid-stance",
                 "v_x (m/s): body point fore-aft velocity relative to the stance foot at mid-stance",
                 "v_z (m/s): body point lateral velocity relative to the stance foot at mid-stance"};
  j["outputs"] = {"fore_aft: u_x (m), swing-foot landing position from the stance foot, + forward",
                  "lateral: u_z (m), swing-foot landing position from the stance foot, + right"};
  j["mid_stance_fraction_of_single_support"] = m.mid_stance_fraction;
  j["g_m_per_s2"] = kGravity;
  j["leg_length_m"] = m.leg_length;
  j["omega0_rad_per_s"] = m.getOmega0();
  for (Side st : kSides) {
    const StanceFit& sf = m.getStance(st);
    nlohmann::ordered_json s;
    s["wang_fore_aft"] = fitToJson(sf.fore_aft, "m");
    s["wang_lateral"] = fitToJson(sf.lateral, "m");
    s["hof"] = {{"offset_x_m", sf.hof.offset.x()}, {"offset_z_m", sf.hof.offset.y()},
                {"sd_x_m", sf.hof.sd.x()},        {"sd_z_m", sf.hof.sd.y()},
                {"n", sf.hof.n}};
    j[std::string("stance_") + getSideName(st)] = s;
  }
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw InputError(fmt::format("{}: cannot write the file", path.string()));
  out << j.dump(2) << '\n';
}

FootPlacementModel readFootPlacementModelJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the file", path.string()));
  FootPlacementModel m;
  try {
    nlohmann::json j;
    in >> j;
    if (j.at("format").get<std::string>() != "exoguard foot placement model 1")
      throw std::runtime_error("format '" + j.at("format").get<std::string>() +
                               "', expected 'exoguard foot placement model 1'");
    m.metadata = j.at("metadata");
    const std::string bp = j.at("body_point").get<std::string>();
    if (bp != "com" && bp != "pelvis") throw std::runtime_error("body_point '" + bp + "', expected com or pelvis");
    m.body_point = bp == "com" ? BodyPoint::Com : BodyPoint::Pelvis;
    m.mid_stance_fraction = j.at("mid_stance_fraction_of_single_support").get<double>();
    m.leg_length = j.at("leg_length_m").get<double>();
    if (!(m.leg_length > 0)) throw std::runtime_error("leg_length_m must be > 0");
    for (Side st : kSides) {
      const auto& s = j.at(std::string("stance_") + getSideName(st));
      StanceFit& sf = m.stance[toIndex(st)];
      sf.fore_aft = fitFromJson(s.at("wang_fore_aft"));
      sf.lateral = fitFromJson(s.at("wang_lateral"));
      const auto& h = s.at("hof");
      sf.hof.offset = {h.at("offset_x_m").get<double>(), h.at("offset_z_m").get<double>()};
      sf.hof.sd = {h.at("sd_x_m").get<double>(), h.at("sd_z_m").get<double>()};
      sf.hof.n = h.at("n").get<int>();
    }
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: {}", path.string(), e.what()));
  }
  return m;
}

std::vector<PushEvent> detectPushes(const GaitTrial& trial, double threshold) {
  std::vector<PushEvent> out;
  const int n = trial.getNumSamples();
  if (trial.F_GPush.cols() != n) return out;
  const double dt = trial.getTimeStep();
  bool on = false;
  PushEvent cur;
  double peak = 0;
  for (int i = 0; i < n; ++i) {
    const double f = trial.F_GPush.col(i).norm();
    if (f > threshold) {
      if (!on) { cur = PushEvent{}; cur.t_start = trial.time(i); peak = 0; on = true; }
      cur.t_end = trial.time(i);
      cur.impulse += f * dt;
      if (f > peak) { peak = f; cur.peak_F_G = trial.F_GPush.col(i); }
    } else if (on) {
      out.push_back(cur);
      on = false;
    }
  }
  if (on) out.push_back(cur);
  return out;
}

std::vector<FootPlacementPrediction> predictFootPlacement(const FootPlacementModel& m,
                                                          const std::vector<Step>& nominal,
                                                          const std::vector<Step>& targets) {
  std::vector<FootPlacementPrediction> out;
  for (const Step& t : targets) {
    const StanceFit& sf = m.getStance(t.stance);
    Eigen::Vector4d s_bar = Eigen::Vector4d::Zero();
    Eigen::Vector2d u_bar = Eigen::Vector2d::Zero(), x_bar = Eigen::Vector2d::Zero();
    int k = 0;
    for (const Step& s : nominal) {
      if (s.stance != t.stance) continue;
      s_bar += s.state_mid;
      u_bar += s.foot;
      x_bar += s.xcom_landing;
      ++k;
    }
    FootPlacementPrediction p;
    p.step = t;
    if (k > 0) {
      s_bar /= k; u_bar /= k; x_bar /= k;
    } else {
      p.nominal_from_reference = true;
      s_bar = sf.fore_aft.mean_input;
      u_bar = {sf.fore_aft.mean_output, sf.lateral.mean_output};
      x_bar = u_bar - sf.hof.offset;
    }
    p.nominal_foot = u_bar;
    const Eigen::Vector4d ds = t.state_mid - s_bar;
    p.predicted_wang = u_bar + Eigen::Vector2d(sf.fore_aft.gains.dot(ds), sf.lateral.gains.dot(ds));
    p.predicted_hof = u_bar + (t.xcom_landing - x_bar);
    p.error_wang = (p.predicted_wang - t.foot).norm();
    p.error_hof = (p.predicted_hof - t.foot).norm();
    out.push_back(p);
  }
  return out;
}

std::vector<StrategyGain> compareFootPlacementStrategy(const FootPlacementModel& reference, const std::vector<Step>& steps,
                                                       int min_steps_per_leg, FootPlacementModel* own_fit) {
  int per_leg[2] = {0, 0};
  for (const Step& st : steps) ++per_leg[toIndex(st.stance)];
  for (Side sd : kSides)
    if (per_leg[toIndex(sd)] < min_steps_per_leg)
      throw InputError(fmt::format("foot placement strategy: {} steps with the {} foot in stance, expected at least {}",
                                   per_leg[toIndex(sd)], getSideName(sd), min_steps_per_leg));
  FootPlacementOptions o;
  o.body_point = reference.body_point;
  o.mid_stance_fraction = reference.mid_stance_fraction;
  // The Wang-type gains do not depend on the pendulum length (only Hof's offset does); any positive one serves.
  const FootPlacementModel own = fitFootPlacement(steps, reference.leg_length > 0 ? reference.leg_length : 1.0, o);
  struct Spec {
    const char* name;
    bool fore_aft;
    int input;  // index into (p_x, p_z, v_x, v_z)
    const char* unit;
    const char* what;
  };
  static const Spec kSpecs[] = {{"fore_aft_gain_vx", true, 2, "s", "fore-aft landing on the fore-aft COM velocity"},
                                {"fore_aft_gain_px", true, 0, "1", "fore-aft landing on the fore-aft COM position"},
                                {"lateral_gain_pz", false, 1, "1", "lateral landing on the lateral COM position"},
                                {"lateral_gain_vz", false, 3, "s", "lateral landing on the lateral COM velocity"}};
  std::vector<StrategyGain> out;
  for (Side sd : kSides) {
    const StanceFit& mine = own.getStance(sd);
    const StanceFit& theirs = reference.getStance(sd);
    for (const Spec& sp : kSpecs) {
      const LinearFit& a = sp.fore_aft ? mine.fore_aft : mine.lateral;
      const LinearFit& b = sp.fore_aft ? theirs.fore_aft : theirs.lateral;
      out.push_back({sd, sp.name, sp.unit, sp.what, a.gains(sp.input), b.gains(sp.input), a.n});
    }
  }
  if (own_fit) *own_fit = own;
  return out;
}

}  // namespace exoguard::validation
