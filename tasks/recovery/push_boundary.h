// A stability region's boundary as a push distribution: the largest magnitude survived in each
// direction, so that pushes can be drawn near the boundary, where their outcome is in doubt.
#pragma once

#include <string>
#include <vector>

namespace exoguard::learning {

/// A closed curve of push magnitudes over directions (0 = forward, + = to the left, as model::Push):
/// piecewise linear in the direction between the listed points, wrapping from the last point to the
/// first through +-180 deg. Built from `exoguard stability`'s max_survived_N_by_direction.
class PushBoundary {
public:
    PushBoundary() = default;  ///< empty: no boundary
    /// @param directions_deg strictly increasing, inside [-180, 180], spanning less than 360 deg; at least 3
    /// @param magnitudes_N   one per direction, finite and > 0
    /// @param where          names the source in errors (file and field)
    PushBoundary(std::vector<double> directions_deg, std::vector<double> magnitudes_N, const std::string& where);

    bool empty() const { return m_directions_deg.empty(); }
    /// The boundary's magnitude in `direction_rad` (any angle; wrapped) [N].
    double magnitudeAt(double direction_rad) const;
    /// `scale` times magnitudeAt(direction_rad), clamped to [min_N, max_N] [N]: a push near the boundary.
    double scaledMagnitude(double scale, double direction_rad, double min_N, double max_N) const;
    const std::vector<double>& getDirectionsDeg() const { return m_directions_deg; }
    const std::vector<double>& getMagnitudesN() const { return m_magnitudes_N; }

private:
    std::vector<double> m_directions_deg;
    std::vector<double> m_magnitudes_N;
};

/// Reads max_survived_N_by_direction ([{direction_deg, max_survived_N}, ...]) from the JSON of
/// `exoguard stability --json` or its --out DIR/region.json. Errors name the file and the entry.
PushBoundary loadPushBoundaryJson(const std::string& path);

}  // namespace exoguard::learning
