#include "validation/gait_trial.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "validation/csv_table.h"
#include "validation/errors.h"

namespace exoguard::validation {

const char* getSideSuffix(Side side) { return side == Side::Left ? "l" : "r"; }
const char* getSideName(Side side) { return side == Side::Left ? "left" : "right"; }

const std::vector<std::string>& getCoordinateNames() {
  static const std::vector<std::string> names{
      "hip_flexion_l",      "hip_adduction_l",      "hip_rotation_l",       "knee_flexion_l",
      "ankle_dorsiflexion_l", "ankle_inversion_l",  "hip_flexion_r",        "hip_adduction_r",
      "hip_rotation_r",     "knee_flexion_r",       "ankle_dorsiflexion_r", "ankle_inversion_r",
      "lumbar_extension",   "lumbar_bending",       "lumbar_rotation",      "shoulder_flexion_l",
      "shoulder_adduction_l", "shoulder_rotation_l", "elbow_flexion_l",     "shoulder_flexion_r",
      "shoulder_adduction_r", "shoulder_rotation_r", "elbow_flexion_r"};
  return names;
}

namespace {

constexpr const char* kAxes[3] = {"x", "y", "z"};

struct VectorField {
  std::string prefix;  // column prefix, e.g. "p_GCom"
  Eigen::Matrix3Xd GaitTrial::*member;
};

const std::vector<VectorField>& bodyVectorFields() {
  static const std::vector<VectorField> f{
      {"p_GPelvis", &GaitTrial::p_GPelvis},
      {"v_GPelvis", &GaitTrial::v_GPelvis},
      {"p_GCom", &GaitTrial::p_GCom},
      {"v_GCom", &GaitTrial::v_GCom},
      {"F_GPelvisResidual", &GaitTrial::F_GPelvisResidual},
      {"M_GPelvisResidual", &GaitTrial::M_GPelvisResidual},
      {"F_GPush", &GaitTrial::F_GPush},
  };
  return f;
}

struct FootField {
  std::string prefix;  // e.g. "p_GHeel"
  Eigen::Matrix3Xd FootSignals::*member;
};

const std::vector<FootField>& footVectorFields() {
  static const std::vector<FootField> f{
      {"p_GHeel", &FootSignals::p_GHeel}, {"p_GToe", &FootSignals::p_GToe}, {"F_GFoot", &FootSignals::F_GFoot}};
  return f;
}

bool isKnownCoordinate(const std::string& name) {
  for (const auto& n : getCoordinateNames())
    if (n == name) return true;
  return false;
}

void checkFinite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& source, const std::string& field) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j)))
        throw InputError(fmt::format("{}: field {}: sample {} is {}, expected a finite number", source, field, j,
                                     m(i, j)));
}

void checkVector(const Eigen::Matrix3Xd& m, int n, const std::string& source, const std::string& field) {
  if (m.cols() == 0) return;
  if (m.cols() != n)
    throw InputError(fmt::format("{}: field {}: {} samples, but time has {}", source, field, m.cols(), n));
  checkFinite(m, source, field);
}

}  // namespace

void checkGaitTrial(const GaitTrial& trial, const std::string& source, const std::vector<int>& rowLines) {
  const int n = trial.getNumSamples();
  // "line 305 (sample 303)" when the trial came from a file, else "sample 303".
  const auto at = [&](int i) {
    return static_cast<int>(rowLines.size()) == n ? fmt::format("line {} (sample {})", rowLines[i], i)
                                                  : fmt::format("sample {}", i);
  };
  if (n < 3) throw InputError(fmt::format("{}: field time: {} samples, expected at least 3", source, n));
  checkFinite(trial.time.transpose(), source, "time");
  if (!(trial.body_mass > 0) || !std::isfinite(trial.body_mass))
    throw InputError(fmt::format("{}: field body_mass: {} kg, expected a finite mass > 0 kg "
                                 "(hint: CSV files declare it as '# body_mass = 76.65')",
                                 source, trial.body_mass));
  // Where time fails to increase first (a repeated or swapped row), before the rate: a repeated
  // row shifts the mean step, and the first step would be blamed for it.
  for (int i = 1; i < n; ++i)
    if (!(trial.time(i) > trial.time(i - 1)))
      throw InputError(fmt::format("{}: field time: {}: t = {} s after {} s, expected strictly increasing "
                                   "(a repeated or out-of-order row?)",
                                   source, at(i), trial.time(i), trial.time(i - 1)));
  const double dt = trial.getTimeStep();
  for (int i = 1; i < n; ++i) {
    const double step = trial.time(i) - trial.time(i - 1);
    if (std::abs(step - dt) > 1e-6 * dt + 1e-12)
      throw InputError(fmt::format("{}: field time: step {} s at {} (t = {} s) differs from the mean step "
                                   "{} s; expected a fixed rate (resample first)",
                                   source, step, at(i), trial.time(i), dt));
  }
  for (const auto* map : {&trial.q, &trial.tau}) {
    const std::string what = map == &trial.q ? "q" : "tau";
    for (const auto& [name, v] : *map) {
      if (!isKnownCoordinate(name))
        throw InputError(fmt::format("{}: field {}: unknown coordinate '{}' (expected one of the 23 names in "
                                     "docs/notation.md, e.g. hip_flexion_r)",
                                     source, what, name));
      if (v.size() != n)
        throw InputError(fmt::format("{}: field {}[{}]: {} samples, but time has {}", source, what, name, v.size(), n));
      checkFinite(v.transpose(), source, what + "[" + name + "]");
    }
  }
  for (Side s : kSides) {
    const FootSignals& f = trial.getFoot(s);
    for (const auto& ff : footVectorFields())
      checkVector(f.*(ff.member), n, source, fmt::format("{}_{}", ff.prefix, getSideSuffix(s)));
    if (f.contact.size() != 0) {
      if (f.contact.size() != n)
        throw InputError(fmt::format("{}: field contact_{}: {} samples, but time has {}", source, getSideSuffix(s),
                                     f.contact.size(), n));
      for (int i = 0; i < n; ++i)
        if (f.contact(i) != 0.0 && f.contact(i) != 1.0)
          throw InputError(fmt::format("{}: field contact_{}: {} is {}, expected 0 or 1", source,
                                       getSideSuffix(s), at(i), f.contact(i)));
    }
  }
  for (const auto& vf : bodyVectorFields()) checkVector(trial.*(vf.member), n, source, vf.prefix);
}

GaitTrial readGaitTrialCsv(const std::filesystem::path& path) {
  const CsvTable t = CsvTable::read(path);
  const std::string src = path.string();
  GaitTrial trial;
  const auto& meta = t.getMetadata();
  for (const auto& [k, v] : meta) {
    if (k == "name") {
      trial.name = v;
    } else if (k == "body_mass") {
      char* end = nullptr;
      trial.body_mass = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size())
        throw InputError(fmt::format("{}: metadata body_mass: '{}' is not a number (kg)", src, v));
    } else {
      throw InputError(fmt::format("{}: metadata key '{}' is unknown (known: name, body_mass)", src, k));
    }
  }
  if (meta.count("body_mass") == 0)
    throw InputError(fmt::format("{}: no '# body_mass = <kg>' line before the header", src));
  if (trial.name.empty()) trial.name = path.filename().string();
  auto toVec = [](const std::vector<double>& c) { return Eigen::Map<const Eigen::VectorXd>(c.data(), c.size()); };
  const int n = static_cast<int>(t.getNumRows());
  trial.time = toVec(t.getColumn("time"));
  std::set<std::string> used{"time"};
  for (const auto& c : getCoordinateNames()) {
    if (t.hasColumn(c)) {
      trial.q[c] = toVec(t.getColumn(c));
      used.insert(c);
    }
    if (t.hasColumn("tau_" + c)) {
      trial.tau[c] = toVec(t.getColumn("tau_" + c));
      used.insert("tau_" + c);
    }
  }
  auto readVec = [&](const std::string& prefix, Eigen::Matrix3Xd& m) {
    int present = 0;
    for (const char* a : kAxes) present += t.hasColumn(prefix + "_" + a) ? 1 : 0;
    if (present == 0) return;
    if (present != 3)
      throw InputError(fmt::format("{}: vector {} has {} of its 3 columns {}_x, {}_y, {}_z", src, prefix, present,
                                   prefix, prefix, prefix));
    m.resize(3, n);
    for (int k = 0; k < 3; ++k) {
      const std::string name = prefix + "_" + kAxes[k];
      m.row(k) = toVec(t.getColumn(name)).transpose();
      used.insert(name);
    }
  };
  for (Side s : kSides) {
    FootSignals& f = trial.updFoot(s);
    for (const auto& ff : footVectorFields()) readVec(fmt::format("{}_{}", ff.prefix, getSideSuffix(s)), f.*(ff.member));
    const std::string cn = std::string("contact_") + getSideSuffix(s);
    if (t.hasColumn(cn)) {
      f.contact = toVec(t.getColumn(cn));
      used.insert(cn);
    }
  }
  for (const auto& vf : bodyVectorFields()) readVec(vf.prefix, trial.*(vf.member));
  for (const auto& name : t.getColumnNames())
    if (!used.count(name) && name.rfind("x_", 0) != 0)
      throw InputError(fmt::format("{}: column '{}' is not a GaitTrial signal (see validation/gait_trial.h for "
                                   "the names; prefix user columns with 'x_' to have them ignored)",
                                   src, name));
  checkGaitTrial(trial, src, t.getRowLines());
  return trial;
}

void writeGaitTrialCsv(const GaitTrial& trial, const std::filesystem::path& path) {
  checkGaitTrial(trial, trial.name.empty() ? path.string() : trial.name);
  std::vector<std::string> names{"time"};
  std::vector<std::vector<double>> cols{std::vector<double>(trial.time.data(), trial.time.data() + trial.time.size())};
  auto addVec = [&](const std::string& name, const Eigen::VectorXd& v) {
    names.push_back(name);
    cols.emplace_back(v.data(), v.data() + v.size());
  };
  auto add3 = [&](const std::string& prefix, const Eigen::Matrix3Xd& m) {
    if (m.cols() == 0) return;
    for (int k = 0; k < 3; ++k) addVec(prefix + "_" + kAxes[k], m.row(k).transpose());
  };
  for (const auto& c : getCoordinateNames())
    if (trial.q.count(c)) addVec(c, trial.q.at(c));
  for (const auto& c : getCoordinateNames())
    if (trial.tau.count(c)) addVec("tau_" + c, trial.tau.at(c));
  for (Side s : kSides) {
    const FootSignals& f = trial.getFoot(s);
    for (const auto& ff : footVectorFields()) add3(fmt::format("{}_{}", ff.prefix, getSideSuffix(s)), f.*(ff.member));
    if (f.contact.size()) addVec(std::string("contact_") + getSideSuffix(s), f.contact);
  }
  for (const auto& vf : bodyVectorFields()) add3(vf.prefix, trial.*(vf.member));
  writeCsv(path, names, cols, {{"name", trial.name}, {"body_mass", fmt::format("{:.10g}", trial.body_mass)}});
}

}  // namespace exoguard::validation
