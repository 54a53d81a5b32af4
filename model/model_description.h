// The human model as data: bodies, joints, coordinates, contact spheres (model/data/*.toml).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace exoguard::model {

using Vec3d = std::array<double, 3>;

/// Kinds of joint a body may have to its parent.
enum class JointType { Free, Gimbal, Universal, Pin, Weld };

/// Number of coordinates a joint type carries in the description (Free: 6, not listed).
int coordinateCountOf(JointType type);
const char* toString(JointType type);

/// One rotational coordinate of a joint, in the anatomical sign convention of docs/notation.md.
struct CoordinateDescription {
    std::string name;
    Vec3d axis{};                ///< unit rotation axis in the parent frame at the zero pose
    double range_low = 0;        ///< lower limit [rad]
    double range_high = 0;       ///< upper limit [rad]
    double damping = 0;          ///< joint viscous damping [N m s/rad]
    double stiffness = 0;        ///< passive spring about 0 [N m/rad]
};

/// A rigid body and the joint to its parent; frames parallel to ground at the zero pose.
struct BodyDescription {
    std::string name;
    std::string parent;                   ///< "ground" for the root
    JointType joint = JointType::Weld;
    Vec3d p_PJ{};                         ///< joint (= body origin) from the parent origin, in P [m]
    double mass = 0;                      ///< [kg]
    Vec3d p_BCom{};                       ///< centre of mass from the body origin, in B [m]
    Vec3d inertia_box{};                  ///< solid box whose inertia the body has about its COM [m]
    std::vector<CoordinateDescription> coordinates;
};

/// A contact sphere fixed to a body (against the ground half-space).
struct ContactSphereDescription {
    std::string name;
    std::string body;
    Vec3d p_BS{};                         ///< sphere centre in the body frame [m]
};

struct HumanDescription {
    std::string name;
    std::string source;
    std::string licence;
    std::string file;                     ///< where it was read from (for messages)
    std::vector<BodyDescription> bodies;  ///< parents before children
    std::vector<ContactSphereDescription> contact_spheres;

    double totalMass() const;
    /// Index of a body by name, or -1.
    int findBody(const std::string& name) const;
    /// All coordinate names in body order (the model's actuated-coordinate order).
    std::vector<std::string> coordinateNames() const;
};

/// Reads and checks a model description file (TOML). Unknown keys, missing fields, negative
/// masses, non-orthonormal axes or a body whose parent is not defined before it are errors that
/// name the file, the item and the value (exoguard::InputError).
HumanDescription loadHumanDescription(const std::string& path);

/// The shipped kima port: `${EXOGUARD_DATA_DIR or source}/model/data/kima_human.toml`.
std::string defaultHumanDescriptionPath();

/// Solid-box principal moments of inertia about the COM: m (b^2 + c^2) / 12, ...
Vec3d boxInertia(double mass, const Vec3d& box);

}  // namespace exoguard::model
