#include "tasks/recovery/push_boundary.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/input_error.h"

namespace exoguard::learning {

PushBoundary::PushBoundary(std::vector<double> directions_deg, std::vector<double> magnitudes_N, const std::string& where)
    : m_directions_deg(std::move(directions_deg)), m_magnitudes_N(std::move(magnitudes_N)) {
    const std::size_t n = m_directions_deg.size();
    if (n != m_magnitudes_N.size())
        throw InputError(fmt::format("{}: {} directions but {} magnitudes: expected one magnitude per direction", where, n,
                                     m_magnitudes_N.size()));
    if (n < 3) throw InputError(fmt::format("{}: {} directions: expected at least 3", where, n));
    for (std::size_t i = 0; i < n; ++i) {
        const double d = m_directions_deg[i], m = m_magnitudes_N[i];
        if (!(d >= -180.0 && d <= 180.0))
            throw InputError(fmt::format("{}: direction [{}] = {} deg: expected -180..180", where, i, d));
        if (i > 0 && !(d > m_directions_deg[i - 1]))
            throw InputError(fmt::format("{}: direction [{}] = {} deg after {} deg: expected strictly increasing", where, i,
                                         d, m_directions_deg[i - 1]));
        if (!(std::isfinite(m) && m > 0))
            throw InputError(fmt::format("{}: magnitude [{}] = {} N: expected finite and > 0", where, i, m));
    }
    // -180 and 180 are the same direction: both listed would make a zero-width wrap segment.
    if (!(m_directions_deg.back() - m_directions_deg.front() < 360.0))
        throw InputError(fmt::format("{}: directions span {} to {} deg: expected less than 360 deg (list -180 or 180, not both)",
                                     where, m_directions_deg.front(), m_directions_deg.back()));
}

double PushBoundary::magnitudeAt(double direction_rad) const {
    if (empty()) throw std::logic_error("PushBoundary::magnitudeAt on an empty boundary");
    const auto& d = m_directions_deg;
    const auto& m = m_magnitudes_N;
    // The direction in [d.front(), d.front() + 360).
    double x = std::fmod(direction_rad * 180.0 / M_PI - d.front(), 360.0);
    if (x < 0) x += 360.0;
    x += d.front();
    const std::size_t n = d.size();
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (x <= d[i + 1]) return m[i] + (m[i + 1] - m[i]) * (x - d[i]) / (d[i + 1] - d[i]);
    // Between the last point and the first one, 360 deg on.
    const double span = d.front() + 360.0 - d.back();
    return m.back() + (m.front() - m.back()) * (x - d.back()) / span;
}

double PushBoundary::scaledMagnitude(double scale, double direction_rad, double min_N, double max_N) const {
    return std::clamp(scale * magnitudeAt(direction_rad), min_N, max_N);
}

PushBoundary loadPushBoundaryJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open the push boundary (a stability region's JSON)", path));
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: not valid JSON: {}", path, e.what()));
    }
    const std::string field = "max_survived_N_by_direction";
    if (!j.is_object() || !j.contains(field) || !j[field].is_array())
        throw InputError(fmt::format("{}: no array '{}': expected the JSON of exoguard stability --json or its region.json",
                                     path, field));
    std::vector<double> dirs, mags;
    for (std::size_t i = 0; i < j[field].size(); ++i) {
        const auto& row = j[field][i];
        for (const char* key : {"direction_deg", "max_survived_N"})
            if (!row.is_object() || !row.contains(key) || !row[key].is_number())
                throw InputError(fmt::format("{}: {}[{}].{}: expected a number", path, field, i, key));
        dirs.push_back(row["direction_deg"].get<double>());
        mags.push_back(row["max_survived_N"].get<double>());
    }
    return PushBoundary(std::move(dirs), std::move(mags), fmt::format("{}: {}", path, field));
}

}  // namespace exoguard::learning
