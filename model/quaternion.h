// The one place where quaternion component orders are converted. Simbody and the DeepMimic clip
// store (w, x, y, z); Eigen stores (x, y, z, w) (docs/notation.md).
#pragma once

#include <array>

#include <Eigen/Geometry>
#include <Simbody.h>

namespace exoguard::model {

/// Rotation from a unit quaternion given as (w, x, y, z); normalises first.
inline SimTK::Rotation rotationFromWxyz(double w, double x, double y, double z) {
    return SimTK::Rotation(SimTK::Quaternion(SimTK::Vec4(w, x, y, z)));  // Quaternion normalises
}

/// (w, x, y, z) of a rotation, with w >= 0.
inline std::array<double, 4> wxyzFromRotation(const SimTK::Rotation& R) {
    SimTK::Quaternion q = R.convertRotationToQuaternion();
    const double s = q[0] < 0 ? -1.0 : 1.0;
    return {s * q[0], s * q[1], s * q[2], s * q[3]};
}

/// Eigen quaternion (stored x, y, z, w) from (w, x, y, z).
inline Eigen::Quaterniond eigenFromWxyz(const std::array<double, 4>& wxyz) {
    return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);  // this constructor takes w first
}

inline std::array<double, 4> wxyzFromEigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

/// Spherical interpolation between two rotations, a in [0, 1].
inline SimTK::Rotation slerp(const SimTK::Rotation& R0, const SimTK::Rotation& R1, double a) {
    const auto q0 = wxyzFromRotation(R0), q1 = wxyzFromRotation(R1);
    const Eigen::Quaterniond e = eigenFromWxyz(q0).slerp(a, eigenFromWxyz(q1));
    return rotationFromWxyz(e.w(), e.x(), e.y(), e.z());
}

}  // namespace exoguard::model
