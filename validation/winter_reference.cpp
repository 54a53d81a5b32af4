#include "validation/winter_reference.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "validation/csv_table.h"
#include "validation/errors.h"

namespace exoguard::validation {

std::filesystem::path getDefaultReferenceDataDir() {
  return std::filesystem::path(EXOGUARD_SOURCE_DIR) / "reference_data";
}

const CycleCurve& WinterReference::getCurve(const std::string& name) const {
  const auto it = curves.find(name);
  if (it == curves.end()) throw InputError(fmt::format("{}: no reference curve '{}'", table_file, name));
  return it->second;
}

Eigen::VectorXd shiftCycle(const Eigen::VectorXd& x, double shift_pct) {
  const int n = static_cast<int>(x.size());
  EXOGUARD_VALIDATION_DEMAND(n >= 3);
  const int m = n - 1;  // period in samples; x(m) == x(0)
  Eigen::VectorXd y(n);
  for (int k = 0; k < n; ++k) {
    double u = k - shift_pct * m / 100.0;
    u = std::fmod(u, m);
    if (u < 0) u += m;
    const int i = static_cast<int>(std::floor(u + 1e-12)) % m;
    const double a = std::max(0.0, u - i);
    y(k) = (1 - a) * x(i) + a * x(i + 1);
  }
  return y;
}

WinterReference WinterReference::shiftedByHalfCycle() const {
  WinterReference r = *this;
  for (auto& [name, c] : r.curves) {
    c.mean = shiftCycle(c.mean, 50.0);
    if (c.sd.size()) c.sd = shiftCycle(c.sd, 50.0);
    if (c.sd_is_floor.size()) c.sd_is_floor = shiftCycle(c.sd_is_floor, 50.0);
  }
  r.toe_off_pct = std::fmod(toe_off_pct + 50.0, 100.0);
  return r;
}

namespace {

Eigen::VectorXd to101(const std::vector<double>& v51, const std::string& file, const std::string& col) {
  if (v51.size() != 51)
    throw InputError(fmt::format("{}: column '{}' has {} rows, expected 51 (0..100 % in 2 % steps)", file, col,
                                 v51.size()));
  Eigen::VectorXd y(kCyclePoints);
  for (int k = 0; k < kCyclePoints; ++k) {
    const int i = k / 2;
    y(k) = (k % 2 == 0) ? v51[i] : 0.5 * (v51[i] + v51[i + 1]);
  }
  return y;
}

}  // namespace

WinterReference loadWinterReference(const std::filesystem::path& csv_path) {
  const CsvTable t = CsvTable::read(csv_path);
  const std::string file = csv_path.string();
  WinterReference r;
  r.table_file = file;
  const auto& pct = t.getColumn("pct");
  if (pct.size() != 51) throw InputError(fmt::format("{}: {} rows, expected 51", file, pct.size()));
  for (int i = 0; i < 51; ++i)
    if (std::abs(pct[i] - 2.0 * i) > 1e-9)
      throw InputError(fmt::format("{}: column 'pct': row {} is {}, expected {}", file, i + 2, pct[i], 2 * i));
  const double deg = M_PI / 180.0;
  struct Map { const char* key; const char* col; const char* sd; const char* floor; double scale; };
  const Map maps[] = {
      {"hip_flexion", "hip_flexion_deg", "hip_flexion_sd_deg", "hip_flexion_sd_is_floor", deg},
      {"knee_flexion", "knee_flexion_deg", "knee_flexion_sd_deg", "knee_flexion_sd_is_floor", deg},
      {"ankle_dorsiflexion", "ankle_dorsiflexion_deg", "ankle_dorsiflexion_sd_deg", "ankle_dorsiflexion_sd_is_floor", deg},
      {"grf_x", "grf_x_N_per_kg", "grf_x_sd_N_per_kg", "grf_x_sd_is_floor", 1.0},
      {"grf_y", "grf_y_N_per_kg", "grf_y_sd_N_per_kg", "grf_y_sd_is_floor", 1.0},
      {"hip_flexion_moment", "hip_flexion_moment_Nm_per_kg", nullptr, nullptr, 1.0},
      {"knee_flexion_moment", "knee_flexion_moment_Nm_per_kg", nullptr, nullptr, 1.0},
      {"ankle_dorsiflexion_moment", "ankle_dorsiflexion_moment_Nm_per_kg", nullptr, nullptr, 1.0},
  };
  for (const Map& m : maps) {
    std::vector<double> v = t.getColumn(m.col);
    if (std::string(m.key) == "ankle_dorsiflexion_moment") {
      const auto& flag = t.getColumn("ankle_moment_suspect");
      for (int i = 0; i < 51; ++i) {
        if (flag[i] == 0.0) continue;
        if (flag[i] != 1.0 || i == 0 || i == 50 || flag[i - 1] != 0.0 || flag[i + 1] != 0.0)
          throw InputError(fmt::format("{}: column 'ankle_moment_suspect': row {} is {}; expected 0 or an isolated "
                                       "1 inside the cycle",
                                       file, i + 2, flag[i]));
        v[i] = 0.5 * (v[i - 1] + v[i + 1]);
      }
    }
    CycleCurve c;
    c.mean = to101(v, file, m.col) * m.scale;
    if (m.sd) {
      c.sd = to101(t.getColumn(m.sd), file, m.sd) * m.scale;
      for (int i = 0; i < kCyclePoints; ++i)
        if (!(c.sd(i) > 0))
          throw InputError(fmt::format("{}: column '{}': SD {} at {} %, expected > 0", file, m.sd, c.sd(i), i));
      const auto& fl = t.getColumn(m.floor);
      for (int i = 0; i < 51; ++i)
        if (fl[i] != 0.0 && fl[i] != 1.0)
          throw InputError(fmt::format("{}: column '{}': row {} is {}, expected 0 or 1", file, m.floor, i + 2, fl[i]));
      // An interpolated point is a floor if either neighbour is.
      c.sd_is_floor.resize(kCyclePoints);
      for (int k = 0; k < kCyclePoints; ++k)
        c.sd_is_floor(k) = (k % 2 == 0) ? fl[k / 2] : std::max(fl[k / 2], fl[k / 2 + 1]);
    }
    c.num_strides = 0;
    r.curves[m.key] = c;
  }
  const auto& grf = t.getColumn("grf_y_N_per_kg");
  for (int i = 1; i < 51; ++i)
    if (grf[i] == 0.0) { r.toe_off_pct = 2.0 * (i - 1); break; }

  std::filesystem::path meta_path = csv_path;
  meta_path.replace_extension(".meta.json");
  std::ifstream in(meta_path);
  if (!in) throw InputError(fmt::format("{}: the metadata file is missing (every reference table has one)",
                                        meta_path.string()));
  nlohmann::json meta;
  try {
    in >> meta;
    r.citation = meta.at("citation").get<std::string>();
    r.stride_duration = meta.at("subject").at("stride_duration_s").get<double>();
    r.walking_speed = meta.at("subject").at("walking_speed_m_per_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: {}", meta_path.string(), e.what()));
  }
  return r;
}

}  // namespace exoguard::validation
