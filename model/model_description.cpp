#include "model/model_description.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "config/data_paths.h"
#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::model {

int coordinateCountOf(JointType type) {
    switch (type) {
        case JointType::Free: return 0;  // the root's 6 DoF are not listed as coordinates
        case JointType::Gimbal: return 3;
        case JointType::Universal: return 2;
        case JointType::Pin: return 1;
        case JointType::Weld: return 0;
    }
    return 0;
}

const char* toString(JointType type) {
    switch (type) {
        case JointType::Free: return "free";
        case JointType::Gimbal: return "gimbal";
        case JointType::Universal: return "universal";
        case JointType::Pin: return "pin";
        case JointType::Weld: return "weld";
    }
    return "?";
}

double HumanDescription::totalMass() const {
    double m = 0;
    for (const auto& b : bodies) m += b.mass;
    return m;
}

int HumanDescription::findBody(const std::string& n) const {
    for (std::size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i].name == n) return static_cast<int>(i);
    return -1;
}

std::vector<std::string> HumanDescription::coordinateNames() const {
    std::vector<std::string> names;
    for (const auto& b : bodies)
        for (const auto& c : b.coordinates) names.push_back(c.name);
    return names;
}

Vec3d boxInertia(double m, const Vec3d& s) {
    return {m * (s[1] * s[1] + s[2] * s[2]) / 12.0, m * (s[0] * s[0] + s[2] * s[2]) / 12.0,
            m * (s[0] * s[0] + s[1] * s[1]) / 12.0};
}

std::string defaultHumanDescriptionPath() { return dataPath("model/data/kima_human.toml"); }

namespace {

JointType parseJointType(StrictTable& t) {
    const std::string s = t.requireString("joint");
    if (s == "free") return JointType::Free;
    if (s == "gimbal") return JointType::Gimbal;
    if (s == "universal") return JointType::Universal;
    if (s == "pin") return JointType::Pin;
    if (s == "weld") return JointType::Weld;
    throw InputError(fmt::format("{} = '{}': expected one of free, gimbal, universal, pin, weld",
                                 t.where("joint"), s));
}

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void checkAxes(const BodyDescription& b, const StrictTable& t) {
    for (std::size_t i = 0; i < b.coordinates.size(); ++i) {
        const auto& a = b.coordinates[i].axis;
        if (std::abs(std::sqrt(dot(a, a)) - 1.0) > 1e-9)
            throw InputError(fmt::format("{}: coordinate '{}' axis [{}, {}, {}]: expected a unit vector",
                                         t.where("coordinates"), b.coordinates[i].name, a[0], a[1], a[2]));
        for (std::size_t j = 0; j < i; ++j) {
            if (std::abs(dot(a, b.coordinates[j].axis)) > 1e-9)
                throw InputError(fmt::format("{}: axes of '{}' and '{}' are not orthogonal",
                                             t.where("coordinates"), b.coordinates[j].name,
                                             b.coordinates[i].name));
        }
    }
}

// A position in a body frame: finite (StrictTable's) and within a human body's size, so that a
// typo such as 1e300 is an error here, not a diverging simulation later.
constexpr double kMaxOffset = 2.0;  // [m]
Vec3d requirePosition(StrictTable& t, const std::string& key, const std::string& body) {
    const Vec3d p = t.requireVec3(key);
    for (double v : p)
        if (!(std::abs(v) <= kMaxOffset))
            throw InputError(fmt::format("{} = [{}, {}, {}] (body '{}'): expected each component within +-{} m",
                                         t.where(key), p[0], p[1], p[2], body, kMaxOffset));
    return p;
}

}  // namespace

HumanDescription loadHumanDescription(const std::string& path) {
    toml::table root = parseTomlFile(path);
    StrictTable top(root, path, "");
    HumanDescription d;
    d.file = path;
    d.name = top.requireString("name");
    d.source = top.getString("source", "");
    d.licence = top.getString("licence", "");

    std::set<std::string> coordNames;
    for (auto& bt : top.requireTableArray("body")) {
        BodyDescription b;
        b.name = bt.requireString("name");
        b.parent = bt.requireString("parent");
        if (d.findBody(b.name) >= 0)
            throw InputError(fmt::format("{}: body '{}' defined twice", bt.where("name"), b.name));
        if (b.parent != "ground" && d.findBody(b.parent) < 0)
            throw InputError(fmt::format("{} = '{}' (body '{}'): expected a body defined above it or 'ground'",
                                         bt.where("parent"), b.parent, b.name));
        b.joint = parseJointType(bt);
        if ((b.parent == "ground") != (b.joint == JointType::Free))
            throw InputError(fmt::format("{} (body '{}'): only the root body has a free joint, and it is "
                                         "the only child of ground", bt.where("joint"), b.name));
        b.p_PJ = requirePosition(bt, "location_in_parent_m", b.name);
        b.mass = bt.requireDouble("mass_kg");
        if (!(b.mass > 0 && b.mass <= 300))
            throw InputError(fmt::format("{} = {} (body '{}'): expected a mass in (0, 300] kg", bt.where("mass_kg"),
                                         b.mass, b.name));
        b.p_BCom = requirePosition(bt, "com_m", b.name);
        b.inertia_box = bt.requireVec3("inertia_box_m");
        for (double s : b.inertia_box)
            if (!(s > 0 && s <= kMaxOffset))
                throw InputError(fmt::format("{} (body '{}'): box sides must be in (0, {}] m, got {}",
                                             bt.where("inertia_box_m"), b.name, kMaxOffset, s));
        for (auto& ct : bt.getTableArray("coordinates")) {
            CoordinateDescription c;
            c.name = ct.requireString("name");
            c.axis = ct.requireVec3("axis");
            auto r = ct.requireVec2("range_rad");
            c.range_low = r[0];
            c.range_high = r[1];
            if (!(c.range_low <= c.range_high && c.range_low >= -2 * M_PI && c.range_high <= 2 * M_PI))
                throw InputError(fmt::format("{}: coordinate '{}' range [{}, {}]: expected -2 pi <= low <= high <= 2 pi rad",
                                             ct.where("range_rad"), c.name, r[0], r[1]));
            c.damping = ct.getDoubleIn("damping_Nms_per_rad", 0.0, 0.0, 1e4, "N m s/rad");
            c.stiffness = ct.getDoubleIn("stiffness_Nm_per_rad", 0.0, 0.0, 1e5, "N m/rad");
            ct.finish();
            if (!coordNames.insert(c.name).second)
                throw InputError(fmt::format("{}: coordinate '{}' defined twice", ct.where("name"), c.name));
            b.coordinates.push_back(c);
        }
        const int expected = coordinateCountOf(b.joint);
        if (static_cast<int>(b.coordinates.size()) != expected)
            throw InputError(fmt::format("{} (body '{}'): a {} joint needs {} coordinates, got {}",
                                         bt.where("joint"), b.name, toString(b.joint), expected,
                                         b.coordinates.size()));
        checkAxes(b, bt);
        bt.finish();
        d.bodies.push_back(std::move(b));
    }
    if (d.bodies.empty() || d.bodies.front().joint != JointType::Free)
        throw InputError(fmt::format("{}: the first body must be the free root (the pelvis)", path));

    for (auto& st : top.getTableArray("contact_sphere")) {
        ContactSphereDescription s;
        s.name = st.requireString("name");
        s.body = st.requireString("body");
        if (d.findBody(s.body) < 0)
            throw InputError(fmt::format("{} = '{}': no such body", st.where("body"), s.body));
        s.p_BS = requirePosition(st, "location_m", s.body);
        st.finish();
        d.contact_spheres.push_back(s);
    }
    top.finish();
    return d;
}

}  // namespace exoguard::model
