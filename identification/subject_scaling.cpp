#include "identification/subject_scaling.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "config/input_error.h"
#include "validation/csv_table.h"

namespace exoguard::validation {

namespace {
model::Vec3d scaled(const model::Vec3d& v, double f) { return {v[0] * f, v[1] * f, v[2] * f}; }
std::string vec(const model::Vec3d& v) { return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v[0], v[1], v[2]); }
std::string quote(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}
}  // namespace

model::HumanDescription scaleHumanDescription(const model::HumanDescription& base, const ScalingFactors& f,
                                              const std::string& name) {
  if (!(f.other > 0) || !std::isfinite(f.other))
    throw InputError(fmt::format("scaling factor for the other segments = {}: expected > 0", f.other));
  for (const auto& [body, factor] : f.segment) {
    if (base.findBody(body) < 0)
      throw InputError(fmt::format("scaling factor for body '{}': no such body in {}", body, base.file));
    if (!(factor > 0) || !std::isfinite(factor))
      throw InputError(fmt::format("scaling factor for body '{}' = {}: expected > 0", body, factor));
  }
  if (!(f.body_mass >= 0) || !std::isfinite(f.body_mass))
    throw InputError(fmt::format("body mass = {} kg: expected > 0 (or 0 to keep the model's)", f.body_mass));
  auto factorOf = [&](const std::string& body) {
    auto it = f.segment.find(body);
    return it == f.segment.end() ? f.other : it->second;
  };
  const double massFactor = f.body_mass > 0 ? f.body_mass / base.totalMass() : 1.0;
  model::HumanDescription d = base;
  d.name = name;
  d.file.clear();
  for (auto& b : d.bodies) {
    const double k = factorOf(b.name);
    b.p_BCom = scaled(b.p_BCom, k);
    b.inertia_box = scaled(b.inertia_box, k);
    b.mass *= massFactor;
    // The joint sits in the parent's frame: it scales with the parent.
    if (b.parent != "ground") b.p_PJ = scaled(b.p_PJ, factorOf(b.parent));
  }
  for (auto& s : d.contact_spheres) s.p_BS = scaled(s.p_BS, factorOf(s.body));
  return d;
}

double calcDescriptionHeight(const model::HumanDescription& human, double sphere_radius) {
  std::vector<model::Vec3d> origin(human.bodies.size());
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < human.bodies.size(); ++i) {
    const auto& b = human.bodies[i];
    const int p = b.parent == "ground" ? -1 : human.findBody(b.parent);
    for (int k = 0; k < 3; ++k) origin[i][k] = (p < 0 ? 0.0 : origin[p][k]) + b.p_PJ[k];
    top = std::max(top, origin[i][1] + b.p_BCom[1] + 0.5 * b.inertia_box[1]);
  }
  for (const auto& s : human.contact_spheres)
    bottom = std::min(bottom, origin[human.findBody(s.body)][1] + s.p_BS[1] - sphere_radius);
  if (human.contact_spheres.empty()) {
    for (size_t i = 0; i < human.bodies.size(); ++i)
      bottom = std::min(bottom, origin[i][1] + human.bodies[i].p_BCom[1] - 0.5 * human.bodies[i].inertia_box[1]);
  }
  return top - bottom;
}

void writeHumanDescription(const model::HumanDescription& h, const std::filesystem::path& path,
                           const std::string& header) {
  std::ostringstream o;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  o << "\nname = " << quote(h.name) << "\n";
  o << "source = " << quote(h.source) << "\n";
  o << "licence = " << quote(h.licence) << "\n";
  for (const auto& b : h.bodies) {
    o << "\n[[body]]\nname = " << quote(b.name) << "\nparent = " << quote(b.parent) << "\njoint = \""
      << model::toString(b.joint) << "\"\n";
    o << "location_in_parent_m = " << vec(b.p_PJ) << "\n";
    o << fmt::format("mass_kg = {:.17g}\n", b.mass);
    o << "com_m = " << vec(b.p_BCom) << "\n";
    o << "inertia_box_m = " << vec(b.inertia_box) << "\n";
    if (!b.coordinates.empty()) {
      o << "coordinates = [\n";
      for (const auto& c : b.coordinates) {
        o << "  { name = " << quote(c.name) << ", axis = " << vec(c.axis)
          << fmt::format(", range_rad = [{:.17g}, {:.17g}], damping_Nms_per_rad = {:.17g}", c.range_low,
                         c.range_high, c.damping);
        if (c.stiffness != 0) o << fmt::format(", stiffness_Nm_per_rad = {:.17g}", c.stiffness);
        o << " },\n";
      }
      o << "]\n";
    }
  }
  for (const auto& s : h.contact_spheres)
    o << "\n[[contact_sphere]]\nbody = " << quote(s.body) << "\nname = " << quote(s.name)
      << "\nlocation_m = " << vec(s.p_BS) << "\n";
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream file(path);
  file << o.str();
  if (!file) throw InputError(fmt::format("{}: cannot write the model description", path.string()));
}

// ---- marker trials ------------------------------------------------------------------------------

int MarkerTrial::findMarker(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

MarkerTrial readMarkerCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::read(path, NonFinite::Accept);
  MarkerTrial t;
  t.file = path.string();
  const auto& time = table.getColumn("time_s");
  const int n = static_cast<int>(time.size());
  if (n < 4) throw InputError(fmt::format("{}: {} frames, expected at least 4", t.file, n));
  t.time = Eigen::Map<const Eigen::VectorXd>(time.data(), n);
  const double dt = (t.time(n - 1) - t.time(0)) / (n - 1);
  if (!(dt > 0)) throw InputError(fmt::format("{}: column time_s: not increasing", t.file));
  for (int i = 1; i < n; ++i)
    if (std::abs(t.time(i) - t.time(i - 1) - dt) > 1e-3 * dt)
      throw InputError(fmt::format("{}: column time_s, row {}: step {} s, expected a uniform {} s", t.file, i + 1,
                                   t.time(i) - t.time(i - 1), dt));
  auto endsWith = [](const std::string& s, const std::string& e) {
    return s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
  };
  for (const auto& c : table.getColumnNames()) {
    if (c == "frame" || c == "time_s") continue;
    if (endsWith(c, "_y_m")) {
      const std::string x = c.substr(0, c.size() - 4) + "_x_m";
      if (!table.hasColumn(x)) throw InputError(fmt::format("{}: column {} has no {}", t.file, c, x));
      continue;
    }
    if (!endsWith(c, "_x_m"))
      throw InputError(fmt::format("{}: column '{}': expected frame, time_s or <marker>_x_m / <marker>_y_m", t.file, c));
    const std::string name = c.substr(0, c.size() - 4);
    const std::string y = name + "_y_m";
    if (!table.hasColumn(y)) throw InputError(fmt::format("{}: column {} has no {}", t.file, c, y));
    Eigen::Matrix2Xd m(2, n);
    for (int i = 0; i < n; ++i) m.col(i) << table.getColumn(c)[i], table.getColumn(y)[i];
    t.names.push_back(name);
    t.positions.push_back(m);
  }
  if (t.names.empty()) throw InputError(fmt::format("{}: no marker columns (<marker>_x_m, <marker>_y_m)", t.file));
  return t;
}

namespace {
/// One pass of a 2nd-order Butterworth low-pass (bilinear transform with pre-warping).
Eigen::VectorXd butterworthPass(const Eigen::VectorXd& x, double fc, double fs) {
  const double wc = std::tan(M_PI * fc / fs);
  const double k1 = std::sqrt(2.0) * wc, k2 = wc * wc;
  const double a0 = k2 / (1 + k1 + k2), a1 = 2 * a0, a2 = a0;
  const double b1 = 2 * (1 - k2) / (1 + k1 + k2), b2 = (1 - k1 + k2) / (1 + k1 + k2);
  Eigen::VectorXd y(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double x1 = i > 0 ? x(i - 1) : x(0), x2 = i > 1 ? x(i - 2) : x(0);
    const double y1 = i > 0 ? y(i - 1) : x(0), y2 = i > 1 ? y(i - 2) : x(0);
    y(i) = a0 * x(i) + a1 * x1 + a2 * x2 + b1 * y1 - b2 * y2;
  }
  return y;
}
}  // namespace

void lowPassFilterMarkers(MarkerTrial& trial, double cutoff_hz) {
  if (cutoff_hz == 0) return;
  const int n = trial.getNumFrames();
  const double fs = (n - 1) / (trial.time(n - 1) - trial.time(0));
  if (!(cutoff_hz > 0 && cutoff_hz < 0.5 * fs))
    throw InputError(fmt::format("filter cut-off = {} Hz: expected in (0, {:.4g}) Hz (the Nyquist frequency of {})",
                                 cutoff_hz, 0.5 * fs, trial.file));
  const int pad = std::min(n - 1, 3 * static_cast<int>(std::ceil(fs / cutoff_hz)));
  for (auto& m : trial.positions)
    for (int r = 0; r < 2; ++r) {
      Eigen::VectorXd x = m.row(r).transpose();
      if (!x.allFinite()) continue;  // gaps are not filled: leave such a coordinate raw
      Eigen::VectorXd e(n + 2 * pad);
      for (int i = 0; i < pad; ++i) {
        e(i) = 2 * x(0) - x(pad - i);
        e(n + pad + i) = 2 * x(n - 1) - x(n - 2 - i);
      }
      e.segment(pad, n) = x;
      Eigen::VectorXd f = butterworthPass(e, cutoff_hz, fs);
      f = butterworthPass(f.reverse().eval(), cutoff_hz, fs).reverse().eval();
      m.row(r) = f.segment(pad, n).transpose();
    }
}

namespace {
double median(std::vector<double> v) {
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  if (f.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(f.begin(), f.end());
  const size_t k = f.size() / 2;
  return f.size() % 2 ? f[k] : 0.5 * (f[k - 1] + f[k]);
}
}  // namespace

SagittalSubject fitSagittalMarkerSet(const model::HumanDescription& base, const MarkerTrial& trial, double body_mass,
                                     double height, const std::string& side, const std::string& name) {
  if (side != "r" && side != "l") throw InputError(fmt::format("marker side '{}': expected r or l", side));
  if (!(body_mass > 0) || !std::isfinite(body_mass))
    throw InputError(fmt::format("--mass = {} kg: expected > 0", body_mass));
  if (!(height > 0) || !std::isfinite(height)) throw InputError(fmt::format("--height = {} m: expected > 0", height));
  auto marker = [&](const std::string& m) -> const Eigen::Matrix2Xd& {
    const int i = trial.findMarker(m);
    if (i < 0) throw InputError(fmt::format("{}: marker '{}' missing (columns {}_x_m, {}_y_m)", trial.file, m, m, m));
    return trial.positions[i];
  };
  const auto &rib = marker("rib_cage"), &hip = marker("hip"), &knee = marker("knee"), &ankle = marker("ankle"),
             &heel = marker("heel"), &toe = marker("toe");
  const int n = trial.getNumFrames();
  auto medianDistance = [&](const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b) {
    std::vector<double> d(n);
    for (int i = 0; i < n; ++i) d[i] = (a.col(i) - b.col(i)).norm();
    return median(d);
  };
  SagittalSubject s;
  s.thigh_length = medianDistance(hip, knee);
  s.shank_length = medianDistance(knee, ankle);
  s.foot_length = medianDistance(heel, toe);
  s.trunk_marker_height = medianDistance(rib, hip);
  const std::string thigh = "thigh_" + side, shank = "shank_" + side, foot = "foot_" + side;
  for (const auto& b : {thigh, shank, foot})
    if (base.findBody(b) < 0) throw InputError(fmt::format("{}: no body '{}' to put the markers on", base.file, b));
  auto length = [](const model::Vec3d& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  const auto& shankBody = base.bodies[base.findBody(shank)];
  const auto& footBody = base.bodies[base.findBody(foot)];
  const double kThigh = s.thigh_length / length(shankBody.p_PJ);
  const double kShank = s.shank_length / length(footBody.p_PJ);
  const double kFoot = s.foot_length / footBody.inertia_box[0];
  for (const std::string sd : {"l", "r"}) {
    for (const auto& [b, k] : {std::pair<std::string, double>{"thigh_", kThigh}, {"shank_", kShank}, {"foot_", kFoot}})
      if (base.findBody(b + sd) >= 0) s.factors.segment[b + sd] = k;
  }
  s.factors.body_mass = body_mass;
  // The other segments: the factor that gives the subject's height (height is increasing in it).
  double lo = 0.2, hi = 5.0;
  auto heightAt = [&](double k) {
    ScalingFactors f = s.factors;
    f.other = k;
    return calcDescriptionHeight(scaleHumanDescription(base, f, name));
  };
  if (heightAt(lo) > height || heightAt(hi) < height)
    throw InputError(fmt::format("--height = {} m: no scaling of the trunk, head and arms between x{} and x{} gives it "
                                 "with legs of {:.3f} + {:.3f} m (thigh + shank from the markers)",
                                 height, lo, hi, s.thigh_length, s.shank_length));
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (heightAt(mid) < height ? lo : hi) = mid;
  }
  s.factors.other = 0.5 * (lo + hi);
  s.human = scaleHumanDescription(base, s.factors, name);
  s.model_height = calcDescriptionHeight(s.human);

  // Markers on the scaled model. Hip, knee, ankle: joint centres.
  const auto& sh = s.human;
  const auto toVec3 = [](const model::Vec3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); };
  const SimTK::Vec3 p_PHip = toVec3(sh.bodies[sh.findBody(thigh)].p_PJ);
  const SimTK::Vec3 p_TKnee = toVec3(sh.bodies[sh.findBody(shank)].p_PJ);
  const SimTK::Vec3 p_SAnkle = toVec3(sh.bodies[sh.findBody(foot)].p_PJ);
  // Median position of marker m in a segment frame given by an origin marker and a unit axis.
  auto inFrame = [&](const Eigen::Matrix2Xd& m, const Eigen::Matrix2Xd& origin, const Eigen::Matrix2Xd& from,
                     const Eigen::Matrix2Xd& to, bool axisIsForward) {
    std::vector<double> a(n), b(n);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d d = (to.col(i) - from.col(i)).normalized();
      // Frame axes in G: forward ex, up ey. Either the segment axis is forward (foot: heel->toe)
      // or it points down (shank: knee->ankle, ey = -d).
      const Eigen::Vector2d ex = axisIsForward ? d : Eigen::Vector2d(-d.y(), d.x());
      const Eigen::Vector2d ey(-ex.y(), ex.x());
      const Eigen::Vector2d r = m.col(i) - origin.col(i);
      a[i] = r.dot(ex);
      b[i] = r.dot(ey);
    }
    return SimTK::Vec3(median(a), median(b), 0);
  };
  for (const auto& mname : trial.names) {
    ModelMarker mm;
    mm.name = mname;
    if (mname == "rib_cage") {
      mm.body = "pelvis";
      mm.p_BM = p_PHip + SimTK::Vec3(0, s.trunk_marker_height, 0);
    } else if (mname == "hip") {
      mm.body = "pelvis";
      mm.p_BM = p_PHip;
    } else if (mname == "knee") {
      mm.body = thigh;
      mm.p_BM = p_TKnee;
    } else if (mname == "ankle") {
      mm.body = shank;
      mm.p_BM = p_SAnkle;
    } else if (mname == "fibula") {
      mm.body = shank;
      mm.p_BM = inFrame(trial.positions[trial.findMarker(mname)], knee, knee, ankle, false);
    } else if (mname == "heel" || mname == "toe" || mname == "mt5") {
      mm.body = foot;
      mm.p_BM = inFrame(trial.positions[trial.findMarker(mname)], ankle, heel, toe, true);
    } else {
      mm.weight = 0;  // unknown marker: carried, not fitted
      mm.body = "pelvis";
    }
    // Lateral offsets are not measured in 2-D: the markers lie in the leg's plane.
    mm.p_BM[2] = mm.body == "pelvis" ? p_PHip[2] : 0.0;
    s.markers.push_back(mm);
  }
  return s;
}

FootEvents detectMarkerGaitEvents(const MarkerTrial& trial, const std::string& heel, const std::string& toe,
                                  double fraction) {
  if (!(fraction > 0 && fraction < 1))
    throw InputError(fmt::format("gait-event speed fraction = {}: expected in (0, 1)", fraction));
  const int ih = trial.findMarker(heel), it = trial.findMarker(toe);
  if (ih < 0 || it < 0)
    throw InputError(fmt::format("{}: gait events need markers '{}' and '{}'", trial.file, heel, toe));
  int ir = trial.findMarker("rib_cage");
  if (ir < 0) ir = trial.findMarker("hip");
  if (ir < 0) throw InputError(fmt::format("{}: the walking speed needs a rib_cage or hip marker", trial.file));
  const int n = trial.getNumFrames();
  const Eigen::VectorXd& t = trial.time;
  // Walking speed: least-squares slope of the trunk marker's x.
  const Eigen::VectorXd xr = trial.positions[ir].row(0).transpose();
  const double tm = t.mean(), xm = xr.mean();
  const double speed = ((t.array() - tm) * (xr.array() - xm)).sum() / (t.array() - tm).square().sum();
  const double vth = fraction * std::abs(speed);
  auto forwardSpeed = [&](int m) {
    Eigen::VectorXd v(n);
    const auto& p = trial.positions[m];
    for (int i = 0; i < n; ++i) {
      const int a = std::max(0, i - 1), b = std::min(n - 1, i + 1);
      v(i) = (p(0, b) - p(0, a)) / (t(b) - t(a));
    }
    return v;
  };
  const Eigen::VectorXd vh = forwardSpeed(ih), vt = forwardSpeed(it);
  auto crossing = [&](const Eigen::VectorXd& v, int i) {  // between i-1 and i
    const double a = v(i - 1) - vth, b = v(i) - vth;
    return t(i - 1) + (t(i) - t(i - 1)) * a / (a - b);
  };
  FootEvents e;
  e.source = ContactSource::FootHeight;
  bool inStance = vh(0) < vth && vt(0) < vth;
  for (int i = 1; i < n; ++i) {
    if (!inStance && vh(i - 1) >= vth && vh(i) < vth) {
      e.heel_strike.push_back(crossing(vh, i));
      inStance = true;
    } else if (inStance && vt(i - 1) < vth && vt(i) >= vth) {
      e.toe_off.push_back(crossing(vt, i));
      inStance = false;
    }
  }
  return e;
}

}  // namespace exoguard::validation
