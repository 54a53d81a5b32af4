#include "validation/moore2015.h"

#include <fmt/format.h>

#include <cmath>

#include "validation/csv_table.h"
#include "validation/errors.h"

namespace exoguard::validation {

std::filesystem::path getDefaultMoore2015Dir() {
  return std::filesystem::path(EXOGUARD_SOURCE_DIR) / "reference_data" / "sources" / "moore2015";
}

Eigen::Matrix3Xd calcDerivative(const Eigen::Matrix3Xd& p, double dt) {
  const Eigen::Index n = p.cols();
  EXOGUARD_VALIDATION_DEMAND(n >= 2 && dt > 0);
  Eigen::Matrix3Xd v(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index a = i == 0 ? 0 : i - 1, b = i == n - 1 ? n - 1 : i + 1;
    v.col(i) = (p.col(b) - p.col(a)) / (dt * static_cast<double>(b - a));
  }
  return v;
}

GaitTrial readMoore2015Trial(const std::filesystem::path& dir) {
  const CsvTable data = CsvTable::read(dir / "Moore2013_UnpertPre_data.csv");
  const CsvTable info = CsvTable::read(dir / "Moore2013_SubjectInfo.csv");
  GaitTrial t;
  t.name = "Moore et al. 2015, subject 15, unperturbed treadmill walking at 0.8 m/s (UnpertPre)";
  t.body_mass = info.getColumn("mass").at(0);
  const auto& time = data.getColumn("time");
  const int n = static_cast<int>(time.size());
  // The source's time stamps jitter by ~1e-4 s around 100 Hz: use the nominal grid.
  const double dt = (time.back() - time.front()) / (n - 1);
  if (std::abs(dt - 0.01) > 1e-4)
    throw InputError(fmt::format("{}: mean sample interval {} s, expected 0.01 s (100 Hz)", data.getSource(), dt));
  t.time = Eigen::VectorXd::LinSpaced(n, time.front(), time.front() + dt * (n - 1));
  auto read3 = [&](const std::string& prefix) {
    Eigen::Matrix3Xd m(3, n);
    const char* ax[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const auto& c = data.getColumn(prefix + "_" + ax[k]);
      for (int i = 0; i < n; ++i) m(k, i) = c[i];
    }
    return m;
  };
  t.updFoot(Side::Left).p_GHeel = read3("LeftFoot");
  t.updFoot(Side::Right).p_GHeel = read3("RightFoot");
  t.updFoot(Side::Left).F_GFoot = read3("LeftGRF");
  t.updFoot(Side::Right).F_GFoot = read3("RightGRF");
  // Sagittal angles and moments (see the header for the mapping and how it was established).
  for (Side s : kSides) {
    const std::string src = s == Side::Left ? "Left" : "Right";
    const std::string sfx = std::string("_") + getSideSuffix(s);
    auto col = [&](const std::string& name) {
      const auto& c = data.getColumn(src + name);
      return Eigen::Map<const Eigen::VectorXd>(c.data(), n).eval();
    };
    t.q["hip_flexion" + sfx] = col("HipFlexionAngle");
    t.q["knee_flexion" + sfx] = col("KneeFlexionAngle");
    t.q["ankle_dorsiflexion" + sfx] = -(col("AnklePlantarFlexionAngle").array() + M_PI / 2).matrix();
    t.tau["hip_flexion" + sfx] = col("HipFlexionMoment");
    t.tau["knee_flexion" + sfx] = col("KneeFlexionMoment");
    t.tau["ankle_dorsiflexion" + sfx] = -col("AnklePlantarFlexionMoment");
  }
  t.p_GCom = read3("COM");
  t.v_GCom = calcDerivative(t.p_GCom, dt);
  checkGaitTrial(t, data.getSource());
  return t;
}

}  // namespace exoguard::validation
