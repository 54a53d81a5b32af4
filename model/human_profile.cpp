#include "model/human_profile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "config/data_paths.h"
#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::model {

const char* toString(HumanProfile p) {
    switch (p) {
        case HumanProfile::Paper: return "paper";
        case HumanProfile::Young: return "young";
        case HumanProfile::Older: return "older";
    }
    return "?";
}

HumanProfile parseHumanProfile(const std::string& text, const std::string& what) {
    for (HumanProfile p : {HumanProfile::Paper, HumanProfile::Young, HumanProfile::Older})
        if (text == toString(p)) return p;
    throw InputError(fmt::format("{} = '{}': expected paper, young or older", what, text));
}

namespace {

// max(x, floor), smooth: a quadratic blend over [floor - w, floor + w] (C1), so that the bound's
// slope has no jump where a factor reaches the floor.
double smoothFloor(double x, double floor) {
    constexpr double w = 0.02;
    if (x >= floor + w) return x;
    if (x <= floor - w) return floor;
    const double d = x - (floor - w);
    return floor + d * d / (4 * w);
}

}  // namespace

double strengthAngleFactor(const TorqueGenerator& g, double theta) {
    return smoothFloor(std::cos(g.c2 * (theta - g.c3)), kStrengthFloor);
}

double strengthVelocityFactor(const TorqueGenerator& g, double w) {
    const double k = 2 * g.c4 * g.c5;
    double v;
    if (w >= 0) {
        v = (k + w * (g.c5 - 3 * g.c4)) / (k + w * (2 * g.c5 - 4 * g.c4));
    } else {
        v = (k - w * (g.c5 - 3 * g.c4)) / (k - w * (2 * g.c5 - 4 * g.c4)) * (1 - g.c6 * w);
    }
    // Past the curve's pole (fast enough that the denominator turns) the formula is meaningless:
    // the floor is what is left.
    if (!std::isfinite(v) || (w >= 0 ? k + w * (2 * g.c5 - 4 * g.c4) : k - w * (2 * g.c5 - 4 * g.c4)) <= 0)
        return kStrengthFloor;
    return std::min(smoothFloor(v, kStrengthFloor), kEccentricCap);
}

double strengthBound(const TorqueGenerator& g, double theta, double omega_c) {
    return g.peak * strengthAngleFactor(g, theta) * strengthVelocityFactor(g, omega_c);
}

std::string defaultHumanProfilesPath() { return dataPath("model/data/human_profiles.toml"); }

namespace {

struct AndersonRow {
    double c[6];
};

// Anderson 2007 Table 3 means, keyed "joint,direction,sex,age_group".
std::map<std::string, AndersonRow> readAndersonTable(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open Anderson et al. (2007)'s Table 3", path));
    std::string line;
    std::getline(in, line);
    const std::string expected = "joint,direction,sex,age_group,c1,c2,c3,c4,c5,c6";
    if (line.rfind(expected, 0) != 0)
        throw InputError(fmt::format("{}:1: header '{}': expected it to start with '{}'", path, line, expected));
    std::map<std::string, AndersonRow> rows;
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        if (f.size() < 10) throw InputError(fmt::format("{}:{}: {} fields: expected 14", path, lineNo, f.size()));
        AndersonRow r{};
        for (int i = 0; i < 6; ++i) {
            try {
                std::size_t used = 0;
                r.c[i] = std::stod(f[4 + i], &used);
                if (used != f[4 + i].size() || !std::isfinite(r.c[i])) throw std::invalid_argument("");
            } catch (const std::exception&) {
                throw InputError(fmt::format("{}:{}: c{} = '{}': expected a finite number", path, lineNo, i + 1, f[4 + i]));
            }
        }
        rows[f[0] + "," + f[1] + "," + f[2] + "," + f[3]] = r;
    }
    return rows;
}

}  // namespace

NeuromuscularProfile loadNeuromuscularProfile(HumanProfile profile, const std::string& sex, double mass,
                                              double height, const std::vector<std::string>& coordinates,
                                              const std::string& path) {
    if (profile == HumanProfile::Paper)
        throw InputError("the paper profile is the ideal servo: it has no physiological parameters");
    if (sex != "male" && sex != "female")
        throw InputError(fmt::format("[model.human] sex = '{}': expected male or female", sex));
    if (!(mass > 0 && std::isfinite(mass)) || !(height > 0.5 && height < 2.5))
        throw InputError(fmt::format("the strength scale needs a body mass > 0 kg and a height in (0.5, 2.5) m; "
                                     "got {} kg, {} m", mass, height));
    const toml::table root = parseTomlFile(path);
    StrictTable top(root, path, "");
    const std::string tablePath = dataPath(top.requireString("anderson2007_table"));
    const auto anderson = readAndersonTable(tablePath);

    NeuromuscularProfile out;
    out.profile = profile;
    out.sex = sex;
    out.mass = mass;
    out.height = height;
    auto profiles = top.getTable("profile");
    if (!profiles) throw InputError(fmt::format("{}: no [profile] tables", path));
    auto p = profiles->getTable(toString(profile));
    if (!p) throw InputError(fmt::format("{}: no [profile.{}] table", path, toString(profile)));
    out.age_group = p->requireString("age_group");
    out.activation_time = p->requireDoubleIn("activation_time_s", 1e-3, 0.5, "s");
    out.deactivation_time = p->requireDoubleIn("deactivation_time_s", 1e-3, 0.5, "s");
    out.reflex_delay = p->requireDoubleIn("reflex_delay_s", 0, 0.2, "s");
    out.intrinsic_stiffness_fraction = p->requireDoubleIn("intrinsic_stiffness_fraction", 0, 1, "");
    out.intrinsic_damping_fraction = p->requireDoubleIn("intrinsic_damping_fraction", 0, 1, "");
    p->finish();
    for (const std::string& other : profiles->keys())
        if (other != toString(profile)) profiles->ignore(other);
    profiles->finish();

    const double mgh = mass * 9.81 * height;
    auto row = [&](const std::string& jointDirection, StrictTable& t, const std::string& key) -> const AndersonRow& {
        const std::string k = jointDirection + "," + sex + "," + out.age_group;
        auto it = anderson.find(k);
        if (it == anderson.end())
            throw InputError(fmt::format("{}: '{}' names no row of {} (looked for '{}')", t.where(key), jointDirection,
                                         tablePath, k));
        return it->second;
    };
    auto readGenerator = [&](StrictTable& t, const std::string& key) {
        auto g = t.getTable(key);
        if (!g) throw InputError(fmt::format("{}: expected a table `{} = {{ anderson = ... }}` or `{{ rule = ... }}`",
                                             t.where(key), key));
        TorqueGenerator out_g;
        if (g->has("anderson")) {
            const std::string jd = g->requireString("anderson");
            const AndersonRow& r = row(jd, *g, "anderson");
            out_g.peak = r.c[0] * mgh;
            out_g.c2 = r.c[1];
            out_g.c3 = r.c[2];
            out_g.c4 = r.c[3];
            out_g.c5 = r.c[4];
            out_g.c6 = r.c[5];
            out_g.source = fmt::format("Anderson et al. 2007 Table 3, {} {} {}: c1 = {}", jd, sex, out.age_group, r.c[0]);
        } else {
            const double c1 = g->requireDoubleIn("rule", 1e-3, 1, "(peak / m g h)");
            const std::string shape = g->requireString("shape");
            const double olderFactor = g->requireDoubleIn("older_factor", 0.1, 1.5, "");
            const std::string olderSource = g->requireString("older_source");
            const AndersonRow& r = row(shape, *g, "shape");
            const double factor = profile == HumanProfile::Older ? olderFactor : 1.0;
            out_g.peak = c1 * factor * mgh;
            out_g.c4 = r.c[3];
            out_g.c5 = r.c[4];
            out_g.c6 = r.c[5];
            out_g.source = profile == HumanProfile::Older
                               ? fmt::format("rule {} m g h x {} ({}), velocity curve of Anderson {}", c1, olderFactor,
                                             olderSource, shape)
                               : fmt::format("rule {} m g h, velocity curve of Anderson {}", c1, shape);
        }
        g->finish();
        return out_g;
    };

    std::map<std::string, JointStrength> byName;
    for (StrictTable& gen : top.requireTableArray("generator")) {
        const toml::node* names = gen.find("coordinates");
        const toml::array* arr = names ? names->as_array() : nullptr;
        if (!arr || arr->empty())
            throw InputError(fmt::format("{}: expected a non-empty array of coordinate names", gen.where("coordinates")));
        JointStrength js{readGenerator(gen, "positive"), readGenerator(gen, "negative")};
        gen.finish();
        for (const auto& n : *arr) {
            const auto* s = n.as_string();
            if (!s) throw InputError(fmt::format("{}: expected coordinate names (strings)", gen.where("coordinates")));
            if (byName.count(s->get()))
                throw InputError(fmt::format("{}: coordinate '{}' has two generators", gen.where("coordinates"), s->get()));
            byName[s->get()] = js;
        }
    }
    top.finish();
    for (const std::string& c : coordinates) {
        auto it = byName.find(c);
        if (it == byName.end())
            throw InputError(fmt::format("{}: no [[generator]] for coordinate '{}'", path, c));
        out.joints.push_back(it->second);
    }
    return out;
}

}  // namespace exoguard::model
