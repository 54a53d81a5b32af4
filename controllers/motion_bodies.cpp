#include "controllers/motion_bodies.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/input_error.h"
#include "model/quaternion.h"

namespace exoguard::controllers {

namespace {

// Rounded, without trailing zeros, so that a still body costs few bytes; null for a non-finite value.
std::string num(double v, int decimals) {
    if (!std::isfinite(v)) return "null";
    std::string s = fmt::format("{:.{}f}", v, decimals);
    if (s.find('.') != std::string::npos) {
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

constexpr int kLengthDecimals = 4;      // 0.1 mm
constexpr int kQuaternionDecimals = 4;  // about 2e-4 rad
constexpr int kForceDecimals = 1;       // 0.1 N

void appendVec3(std::string& out, const SimTK::Vec3& v, int decimals) {
    for (int k = 0; k < 3; ++k) out += (out.back() == '[' ? "" : ",") + num(v[k], decimals);
}

nlohmann::ordered_json vec3Json(const SimTK::Vec3& v) {
    auto r = [](double x) { return std::round(x * 1e5) / 1e5; };
    return {r(v[0]), r(v[1]), r(v[2])};
}

struct DrawnBody {
    SimTK::MobilizedBodyIndex index;
    nlohmann::ordered_json description;
};

nlohmann::ordered_json boxShape(const SimTK::Vec3& center_B, const SimTK::Vec3& size) {
    return {{"shape", "box"}, {"center_m", vec3Json(center_B)}, {"size_m", vec3Json(size)}};
}

// A human body's shape from its description. A limb (its inertia box at least twice as long along
// y as across) is a capsule from its joint to its one child's joint, or, at the end of a chain, to
// the point as far beyond the COM as the COM is from the joint (the fall sentinels' rule): its
// inertia box overlaps the next segment (the shank's reaches below the ankle). Every other body is
// its inertia box at its COM, the box DART computes the inertia from.
nlohmann::ordered_json humanShape(const model::HumanDescription& human, const model::BodyDescription& b) {
    const SimTK::Vec3 box(b.inertia_box[0], b.inertia_box[1], b.inertia_box[2]);
    const SimTK::Vec3 p_BCom(b.p_BCom[0], b.p_BCom[1], b.p_BCom[2]);
    std::vector<const model::BodyDescription*> children;
    for (const auto& c : human.bodies)
        if (c.parent == b.name) children.push_back(&c);
    const bool limb = box[1] >= 2 * std::max(box[0], box[2]);
    SimTK::Vec3 p_BEnd(0);
    if (children.size() == 1) p_BEnd = SimTK::Vec3(children[0]->p_PJ[0], children[0]->p_PJ[1], children[0]->p_PJ[2]);
    else if (children.empty()) p_BEnd = 2.0 * p_BCom;
    if (!limb || p_BEnd.norm() < 1e-3) return boxShape(p_BCom, box);
    return {{"shape", "capsule"},
            {"p_BA_m", vec3Json(SimTK::Vec3(0))},
            {"p_BB_m", vec3Json(p_BEnd)},
            {"radius_m", std::round(0.4 * std::min(box[0], box[2]) * 1e5) / 1e5}};
}

std::vector<DrawnBody> listBodies(const model::HumanExoSystem& sys) {
    std::vector<DrawnBody> out;
    const model::HumanDescription& human = sys.getHuman();
    for (int i = 0; i < sys.numBodies(); ++i) {
        const auto& b = human.bodies[i];
        nlohmann::ordered_json d = {{"name", b.name}, {"group", "human"}, {"parent", b.parent}, {"mass_kg", b.mass}};
        d.update(humanShape(human, b));
        out.push_back({sys.getBody(i).getMobilizedBodyIndex(), d});
    }
    if (!sys.hasExo()) return out;
    // The exo's bodies are the frame on the pelvis and one link a thigh, pivoting about the hip
    // centre; their shapes follow the inertia boxes model/human_exo_system.cpp gives them.
    const model::ExoConfig& e = sys.getConfig().exo;
    const SimTK::MobilizedBodyIndex frame = sys.getExoFrame().getMobilizedBodyIndex();
    nlohmann::ordered_json d = {{"name", "exo_frame"}, {"group", "exo"}, {"parent", "pelvis"}, {"mass_kg", e.frame_mass}};
    d.update(boxShape(SimTK::Vec3(e.p_PFrameCom[0], e.p_PFrameCom[1], e.p_PFrameCom[2]),
                      SimTK::Vec3(e.frame_box[0], e.frame_box[1], e.frame_box[2])));
    out.push_back({frame, d});
    const SimTK::SimbodyMatterSubsystem& matter = sys.getMatter();
    std::vector<DrawnBody> links;
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(i);
        if (mb.getParentMobilizedBody().getMobilizedBodyIndex() != frame) continue;
        const bool left = mb.getDefaultInboardFrame().p()[2] < 0;  // -z of G is the person's left
        const double lateral = left ? -1.0 : 1.0;
        nlohmann::ordered_json l = {{"name", left ? "exo_link_l" : "exo_link_r"}, {"group", "exo"},
                                    {"parent", "exo_frame"}, {"mass_kg", e.link_mass}};
        l.update(boxShape(SimTK::Vec3(0, -e.cuff_distance, lateral * e.link_lateral_offset),
                          SimTK::Vec3(0.04, 2 * e.cuff_distance, 0.04)));
        links.push_back({i, l});
    }
    std::sort(links.begin(), links.end(), [](const DrawnBody& a, const DrawnBody& b) {
        return a.description["name"].get<std::string>() < b.description["name"].get<std::string>();
    });
    out.insert(out.end(), links.begin(), links.end());
    return out;
}

void writeRows(std::ostream& out, const char* key, const std::vector<std::string>& rows, bool last) {
    out << "\"" << key << "\": [\n";
    for (std::size_t i = 0; i < rows.size(); ++i) out << rows[i] << (i + 1 < rows.size() ? ",\n" : "\n");
    out << (last ? "]\n" : "],\n");
}

}  // namespace

std::string makeMotionBodiesJson(const model::HumanExoSystem& sys, const std::vector<RecordedStep>& steps,
                                 const std::vector<model::Push>& pushes, const MotionBodiesInfo& info) {
    if (steps.empty()) throw InputError(fmt::format("{}: no recorded steps to write", info.label));
    const double dt = steps.size() > 1 ? steps[1].t - steps[0].t : 0.0;
    // Every k-th step: 500 Hz of control steps is ten times what the eye needs.
    int stride = 1;
    if (dt > 0 && info.max_frame_rate_hz > 0)
        stride = std::max(1, static_cast<int>(std::ceil(1.0 / (info.max_frame_rate_hz * dt) - 1e-9)));
    std::vector<std::size_t> frames;
    for (std::size_t i = 0; i < steps.size(); i += stride) frames.push_back(i);
    if (frames.back() != steps.size() - 1) frames.push_back(steps.size() - 1);  // the last pose (a fall's end)

    const std::vector<DrawnBody> bodies = listBodies(sys);
    const SimTK::MobilizedBody& pelvis = sys.getPelvis();
    SimTK::State s = sys.makeDefaultState();
    const std::array<double, 23> zeros{};
    std::vector<std::string> times, poses, grfs, pushRows;
    bool anyPush = false;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const std::size_t i = frames[f];
        const RecordedStep& r = steps[i];
        // Zero speeds: the poses need positions only, and the centre of pressure then weighs the
        // spheres by their elastic normal force (no damping term, which needs the true speeds).
        sys.setHumanState(s, SimTK::Transform(r.R_GP, r.p_GP), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)),
                          r.q.data(), zeros.data());
        times.push_back(num(r.t, 4));
        std::string row = "[";
        for (const DrawnBody& b : bodies) {
            const SimTK::Transform& X_GB = sys.getMatter().getMobilizedBody(b.index).getBodyTransform(s);
            appendVec3(row, X_GB.p(), kLengthDecimals);
            for (double c : model::wxyzFromRotation(X_GB.R())) row += "," + num(c, kQuaternionDecimals);
        }
        poses.push_back(row + "]");
        row = "[";
        for (int side = 0; side < 2; ++side) {
            const SimTK::Vec3& F = r.F_foot[side];
            appendVec3(row, F, kForceDecimals);
            const SimTK::Vec3 p_GCop = F[1] > 1e-6 ? sys.calcFootCop(s, side) : SimTK::Vec3(SimTK::NaN);
            appendVec3(row, p_GCop, kLengthDecimals);
        }
        grfs.push_back(row + "]");
        // The strongest push over the steps this frame stands for, so that a push shorter than a
        // frame still shows, at its own magnitude.
        const std::size_t end = f + 1 < frames.size() ? frames[f + 1] : steps.size();
        SimTK::Vec3 F_GPush(0);
        for (std::size_t j = i; j < end; ++j) {
            const double t1 = j + 1 < steps.size() ? steps[j + 1].t : steps[j].t + dt;
            const SimTK::Vec3 F = model::calcAveragePushForce(pushes, steps[j].t, t1);
            if (F.norm() > F_GPush.norm()) F_GPush = F;
        }
        // Under the file's 0.1 N: the round-off overlap of a push that ends or starts at a step's edge.
        if (F_GPush.norm() >= 0.05) {
            anyPush = true;
            const SimTK::Vec3 p_GPcom = pelvis.findStationLocationInGround(s, pelvis.getBodyMassCenterStation(s));
            row = "[";
            appendVec3(row, F_GPush, kForceDecimals);
            appendVec3(row, p_GPcom, kLengthDecimals);
            pushRows.push_back(row + "]");
        } else {
            pushRows.push_back("null");
        }
    }

    nlohmann::ordered_json meta;
    meta["format"] = "exoguard_motion_bodies";
    meta["format_version"] = 1;
    meta["label"] = info.label;
    meta["command"] = info.command;
    meta["commit"] = info.commit;
    meta["frame"] = "G: ground, x forward (walking direction), y up, z to the right (docs/notation.md); each body "
                    "frame B has its origin at the joint to its parent and is parallel to G at the zero pose";
    meta["units"] = {{"length", "m"}, {"force", "N"}, {"time", "s"}, {"mass", "kg"}};
    meta["frame_rate_hz"] = dt > 0 ? std::round(1.0 / (stride * dt) * 1e3) / 1e3 : 0.0;
    meta["num_frames"] = frames.size();
    meta["human_mass_kg"] = sys.getHumanMass();
    meta["exo"] = model::toString(sys.getConfig().exo.variant);
    meta["pushes"] = nlohmann::ordered_json::array();
    for (const auto& p : pushes)
        meta["pushes"].push_back({{"magnitude_N", p.magnitude}, {"direction_deg", p.direction * 180.0 / SimTK::Pi},
                                  {"start_s", p.start}, {"duration_s", p.duration}});
    meta["columns"] = {
        {"X_GB", {"p_GB_x_m", "p_GB_y_m", "p_GB_z_m", "q_GB_w", "q_GB_x", "q_GB_y", "q_GB_z"}},
        {"X_GB_layout", "per frame, these 7 numbers for each body in the order of 'bodies'"},
        {"grf", {"F_GFoot_l_x_N", "F_GFoot_l_y_N", "F_GFoot_l_z_N", "p_GCop_l_x_m", "p_GCop_l_y_m", "p_GCop_l_z_m",
                 "F_GFoot_r_x_N", "F_GFoot_r_y_N", "F_GFoot_r_z_N", "p_GCop_r_x_m", "p_GCop_r_y_m", "p_GCop_r_z_m"}},
        {"push", {"F_GPush_x_N", "F_GPush_y_N", "F_GPush_z_N", "p_GPcom_x_m", "p_GPcom_y_m", "p_GPcom_z_m"}}};
    meta["any_push"] = anyPush;

    std::ostringstream out;
    const std::string head = meta.dump();
    out << head.substr(0, head.size() - 1) << ",\n\"bodies\": [\n";
    for (std::size_t b = 0; b < bodies.size(); ++b)
        out << bodies[b].description.dump() << (b + 1 < bodies.size() ? ",\n" : "\n");
    out << "],\n\"time_s\": [";
    for (std::size_t f = 0; f < times.size(); ++f) out << (f ? "," : "") << times[f];
    out << "],\n";
    writeRows(out, "X_GB", poses, false);
    writeRows(out, "grf", grfs, false);
    writeRows(out, "push", pushRows, true);
    out << "}\n";
    return out.str();
}

void writeMotionBodiesJson(const std::string& path, const model::HumanExoSystem& sys,
                           const std::vector<RecordedStep>& steps, const std::vector<model::Push>& pushes,
                           const MotionBodiesInfo& info) {
    if (steps.empty()) throw InputError(fmt::format("{}: no recorded steps to write", path));
    writeMotionBodiesText(path, makeMotionBodiesJson(sys, steps, pushes, info));
}

void writeMotionBodiesText(const std::string& path, const std::string& json) {
    std::ofstream out(path + ".tmp");
    if (!out) throw InputError(fmt::format("{}: cannot write", path));
    out << json;
    out.close();
    if (!out || std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
        throw InputError(fmt::format("{}: cannot write the finished file", path));
}

void writeMotionBodiesScript(const std::string& path, const std::string& jsonPath) {
    std::ifstream in(jsonPath);
    if (!in) throw InputError(fmt::format("{}: cannot read", jsonPath));
    std::ostringstream json;
    json << in.rdbuf();
    writeMotionBodiesScriptText(path, json.str(), jsonPath.substr(jsonPath.find_last_of('/') + 1));
}

void writeMotionBodiesScriptText(const std::string& path, const std::string& json, const std::string& jsonName) {
    writeMotionBodiesText(path, "// " + jsonName +
                                    " as a script: a page opened from file:// may load scripts but not fetch() files.\n"
                                    "(window.EXOGUARD_MOTIONS = window.EXOGUARD_MOTIONS || []).push(" +
                                    json + ");\n");
}

}  // namespace exoguard::controllers
