#include "model/reference_motion.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/data_paths.h"
#include "config/input_error.h"
#include "model/quaternion.h"

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace exoguard::model {

namespace {

// DeepMimic humanoid3d: hip-to-knee 0.421546 m, knee-to-ankle 0.40987 m (humanoid3d.txt).
constexpr double kClipLegLength = 0.421546 + 0.40987;
constexpr int kClipFrameSize = 44;

// Fits a clip rotation of child relative to parent (both frames parallel to G at rest) onto the
// mobilizer: R_FM = R_PF^T R_PC R_PF, since F and M carry the same rotation R_PF.
void fitRotation(const MobilizedBody& mb, State& s, const Rotation& R_PC) {
    const Rotation& R_PF = mb.getDefaultInboardFrame().R();
    mb.setQToFitRotation(s, Rotation(~R_PF * R_PC * R_PF));
}

double rotationAngle(const Rotation& R) { return std::abs(R.convertRotationToAngleAxis()[0]); }

}  // namespace

std::string ReferenceMotion::defaultTablePath() { return dataPath("reference_data/deepmimic_walk/walk_retargeted.csv"); }

double ReferenceMotion::phaseAt(double t) const {
    double p = std::fmod(t / m_period, 1.0);
    return p < 0 ? p + 1.0 : p;
}

ReferenceMotion ReferenceMotion::loadDeepMimic(const std::string& path, const HumanExoSystem& system) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open the clip", path));
    nlohmann::json j;
    try {
        in >> j;
    } catch (const std::exception& e) {
        throw InputError(fmt::format("{}: not valid JSON: {}", path, e.what()));
    }
    if (!j.contains("Frames") || !j["Frames"].is_array() || j["Frames"].size() < 3)
        throw InputError(fmt::format("{}: expected a 'Frames' array of at least 3 frames", path));
    const auto& frames = j["Frames"];
    ReferenceMotion m;
    const double scale = (system.getHuman().bodies[system.getHuman().findBody("shank_l")].p_PJ[1] +
                          system.getHuman().bodies[system.getHuman().findBody("foot_l")].p_PJ[1]) /
                         -kClipLegLength;
    m.m_report.leg_scale = scale;
    for (const auto& c : system.getCoordinates()) m.m_coordinateNames.push_back(c.name);
    State s = system.makeDefaultState();
    const auto& matter = system.getMatter();
    auto body = [&](const char* n) -> const MobilizedBody& { return system.getBody(n); };
    const int iKneeR = system.findCoordinate("knee_flexion_r"), iKneeL = system.findCoordinate("knee_flexion_l");
    const int iElbowR = system.findCoordinate("elbow_flexion_r"), iElbowL = system.findCoordinate("elbow_flexion_l");
    std::vector<ReferencePose> poses;
    double dt = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const auto& fr = frames[f];
        if (!fr.is_array() || fr.size() != kClipFrameSize)
            throw InputError(fmt::format("{}: frame {} has {} values, expected {}", path, f, fr.size(), kClipFrameSize));
        std::vector<double> v(kClipFrameSize);
        for (int i = 0; i < kClipFrameSize; ++i) v[i] = fr[i].get<double>();
        if (f == 0) dt = v[0];
        else if (f + 1 < frames.size() && std::abs(v[0] - dt) > 1e-6)
            throw InputError(fmt::format("{}: frame {} lasts {} s; ExoGuard needs a constant frame interval ({} s)",
                                         path, f, v[0], dt));
        auto quat = [&](int k) { return rotationFromWxyz(v[k], v[k + 1], v[k + 2], v[k + 3]); };
        const Rotation R_GP = quat(4), R_chest = quat(8), R_hipR = quat(16), R_ankR = quat(21),
                       R_shR = quat(25), R_hipL = quat(30), R_ankL = quat(35), R_shL = quat(39);
        const double kneeR = v[20], elbowR = v[29], kneeL = v[34], elbowL = v[43];
        m.m_clipHinges.push_back({kneeR, elbowR, kneeL, elbowL});

        // Joint angles in a scratch state with the pelvis at the origin.
        system.getPelvis().setQToFitTransform(s, Transform(R_GP, Vec3(0)));
        fitRotation(body("thigh_r"), s, R_hipR);
        fitRotation(body("thigh_l"), s, R_hipL);
        fitRotation(body("foot_r"), s, R_ankR);
        fitRotation(body("foot_l"), s, R_ankL);
        fitRotation(body("upperarm_r"), s, R_shR);
        fitRotation(body("upperarm_l"), s, R_shL);
        fitRotation(body("abdomen"), s, R_chest);
        // Knee flexion is positive here, negative in the clip (both about +-z); elbows agree.
        const auto& cs = system.getCoordinates();
        matter.getMobilizedBody(cs[iKneeR].mobod).setOneQ(s, 0, -kneeR);
        matter.getMobilizedBody(cs[iKneeL].mobod).setOneQ(s, 0, -kneeL);
        matter.getMobilizedBody(cs[iElbowR].mobod).setOneQ(s, 0, elbowR);
        matter.getMobilizedBody(cs[iElbowL].mobod).setOneQ(s, 0, elbowL);
        system.getSystem().realize(s, Stage::Position);
        // The chest's twist goes to the spine pin: what the lumbar universal did not take.
        const Rotation R_PA = ~system.getPelvis().getBodyRotation(s) * body("abdomen").getBodyRotation(s);
        fitRotation(body("thorax"), s, Rotation(~R_PA * R_chest));
        system.getSystem().realize(s, Stage::Position);
        // Fit residuals: what the model's joints could not represent.
        auto residual = [&](const char* child, const char* parent, const Rotation& R_clip) {
            const Rotation R = ~body(parent).getBodyRotation(s) * body(child).getBodyRotation(s);
            const double r = rotationAngle(Rotation(~R * R_clip));
            if (r > m.m_report.max_fit_residual) {
                m.m_report.max_fit_residual = r;
                m.m_report.worst_fit_joint = child;
            }
        };
        residual("thigh_r", "pelvis", R_hipR);
        residual("thigh_l", "pelvis", R_hipL);
        residual("foot_r", "shank_r", R_ankR);
        residual("foot_l", "shank_l", R_ankL);
        residual("upperarm_r", "clavicle_r", R_shR);
        residual("upperarm_l", "clavicle_l", R_shL);
        residual("thorax", "pelvis", R_chest);

        ReferencePose p;
        system.getCoordinateValues(s, p.q.data());
        p.X_GP = Transform(R_GP, scale * Vec3(v[1], v[2], v[3]));
        poses.push_back(p);
    }
    m.finish(system, std::move(poses), dt);
    return m;
}

void ReferenceMotion::finish(const HumanExoSystem& system, std::vector<ReferencePose> frames, double dt) {
    // frames holds one cycle plus the closing frame (= the first pose, advanced by a stride).
    const int n = static_cast<int>(frames.size()) - 1;
    m_dt = dt;
    m_period = n * dt;
    m_cycleAdvance = frames[n].X_GP.p() - frames[0].X_GP.p();
    m_cycleAdvance[1] = 0;
    m_report.period = m_period;
    m_report.stride_length = m_cycleAdvance.norm();
    m_report.speed = m_report.stride_length / m_period;
    frames.pop_back();
    // Height: the clip's vertical motion, offset so that the deepest contact sphere over the
    // cycle sits at the static standing penetration (2.3 mm).
    State s = system.makeDefaultState();
    const double r = system.getConfig().contact.sphere_radius;
    const auto& spheres = system.getHuman().contact_spheres;
    auto lowestSphere = [&](const ReferencePose& p) {
        applyReferencePose(system, p, s);
        double lowest = SimTK::Infinity;
        for (const auto& sp : spheres)
            lowest = std::min(lowest, system.getBody(sp.body).findStationLocationInGround(
                                          s, Vec3(sp.p_BS[0], sp.p_BS[1], sp.p_BS[2]))[1] - r);
        return lowest;
    };
    double lowest = SimTK::Infinity;
    for (const auto& p : frames) lowest = std::min(lowest, lowestSphere(p));
    for (auto& p : frames) p.X_GP.updP()[1] -= lowest + 0.0023;
    m_frames = std::move(frames);
    // Velocities by central differences around the loop.
    for (int i = 0; i < n; ++i) {
        const ReferencePose a = sample((i - 1) * dt), b = sample((i + 1) * dt);
        ReferencePose& p = m_frames[i];
        for (int k = 0; k < HumanExoSystem::kNumActuated; ++k) p.u[k] = (b.q[k] - a.q[k]) / (2 * dt);
        const Rotation dR = b.X_GP.R() * ~a.X_GP.R();  // rotation from a to b, in G
        const SimTK::Vec4 aa = dR.convertRotationToAngleAxis();
        const Vec3 w = aa[0] / (2 * dt) * Vec3(aa[1], aa[2], aa[3]);
        p.V_GP = SpatialVec(w, (b.X_GP.p() - a.X_GP.p()) / (2 * dt));
    }
    // Penetration and stance slide of the contact spheres, at the 2 ms control rate; and, over the
    // first cycle, which foot is in contact at each instant (for the landing phases).
    const double h = 0.002;
    const int perCycle = static_cast<int>(std::floor(m_period / h));
    std::array<std::vector<bool>, 2> footContact{std::vector<bool>(perCycle, false), std::vector<bool>(perCycle, false)};
    std::vector<Vec3> contactStart(spheres.size());
    std::vector<bool> inContact(spheres.size(), false);
    m_report.max_penetration = 0;
    m_report.max_stance_slide = 0;
    int instant = 0;
    for (double t = 0; t < 2 * m_period; t += h, ++instant) {
        applyReferencePose(system, sample(t), s);
        for (std::size_t k = 0; k < spheres.size(); ++k) {
            const auto& sp = spheres[k];
            const Vec3 c = system.getBody(sp.body).findStationLocationInGround(s, Vec3(sp.p_BS[0], sp.p_BS[1], sp.p_BS[2]));
            const double depth = r - c[1];
            if (depth > 0 && instant < perCycle) footContact[sp.body == "foot_r" ? 1 : 0][instant] = true;
            if (depth > 0) {
                m_report.max_penetration = std::max(m_report.max_penetration, depth);
                if (!inContact[k]) contactStart[k] = c;
                inContact[k] = true;
                const Vec3 d = c - contactStart[k];
                m_report.max_stance_slide = std::max(m_report.max_stance_slide, std::hypot(d[0], d[2]));
            } else {
                inContact[k] = false;
            }
        }
    }
    findTouchdownPhases(footContact, h);
}

void ReferenceMotion::findTouchdownPhases(const std::array<std::vector<bool>, 2>& contact, double h) {
    // A landing is a clear instant followed by a contact one, looping around the cycle; the one
    // after the longest clear run is the foot's landing.
    const int n = static_cast<int>(contact[0].size());
    for (int foot = 0; foot < 2; ++foot) {
        m_touchdownPhase[foot] = -1;
        int longest = 0;
        for (int i = 0; i < n; ++i) {
            if (!contact[foot][i] || contact[foot][(i + n - 1) % n]) continue;
            int clear = 0;
            while (clear < n && !contact[foot][(i + n - 1 - clear) % n]) ++clear;
            if (clear > longest) {
                longest = clear;
                m_touchdownPhase[foot] = phaseAt(i * h);
            }
        }
    }
}

ReferencePose ReferenceMotion::sample(double t) const {
    const int n = static_cast<int>(m_frames.size());
    const double cycles = std::floor(t / m_period);
    const double tc = t - cycles * m_period;
    const double x = tc / m_dt;
    int i0 = static_cast<int>(std::floor(x));
    if (i0 >= n) i0 = n - 1;
    const double a = x - i0;
    const int i1 = (i0 + 1) % n;
    const ReferencePose& p0 = m_frames[i0];
    const ReferencePose& p1 = m_frames[i1];
    // The frame after the last one is the first frame one stride on.
    const Vec3 advance1 = (i1 == 0 ? m_cycleAdvance : Vec3(0));
    ReferencePose out;
    for (int k = 0; k < HumanExoSystem::kNumActuated; ++k) {
        out.q[k] = (1 - a) * p0.q[k] + a * p1.q[k];
        out.u[k] = (1 - a) * p0.u[k] + a * p1.u[k];
    }
    const Vec3 pos = (1 - a) * p0.X_GP.p() + a * (p1.X_GP.p() + advance1) + cycles * m_cycleAdvance;
    out.X_GP = Transform(slerp(p0.X_GP.R(), p1.X_GP.R(), a), pos);
    out.V_GP = SpatialVec((1 - a) * p0.V_GP[0] + a * p1.V_GP[0], (1 - a) * p0.V_GP[1] + a * p1.V_GP[1]);
    return out;
}

void applyReferencePose(const HumanExoSystem& system, const ReferencePose& pose, State& state) {
    system.setHumanState(state, pose.X_GP, pose.V_GP, pose.q.data(), pose.u.data());
}

State makeReferenceStartState(const HumanExoSystem& system, const ReferenceMotion& reference, double clipTime,
                              const State* base) {
    State s = base ? *base : system.makeDefaultState();
    s.setTime(0.0);
    applyReferencePose(system, reference.sample(clipTime), s);
    return s;
}

void ReferenceMotion::writeTable(const std::string& path) const {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) throw InputError(fmt::format("{}: cannot write", path));
        out << "time_s,pelvis_x_m,pelvis_y_m,pelvis_z_m,pelvis_qw,pelvis_qx,pelvis_qy,pelvis_qz";
        // Coordinate names come from the model that made the frames.
        for (const auto& name : m_coordinateNames) out << "," << name << "_rad";
        out << "\n";
        out.precision(10);
        for (int i = 0; i <= static_cast<int>(m_frames.size()); ++i) {
            const ReferencePose p = sample(i * m_dt);  // the closing frame carries the stride
            const auto q = wxyzFromRotation(p.X_GP.R());
            out << i * m_dt << "," << p.X_GP.p()[0] << "," << p.X_GP.p()[1] << "," << p.X_GP.p()[2];
            for (double c : q) out << "," << c;
            for (double c : p.q) out << "," << c;
            out << "\n";
        }
    }
    std::rename(tmp.c_str(), path.c_str());
}

ReferenceMotion ReferenceMotion::loadTable(const std::string& path, const HumanExoSystem& system) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open the reference table (regenerate it with "
                                          "`exoguard reference retarget`)", path));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> cols;
    {
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cols.push_back(c);
    }
    const auto& coords = system.getCoordinates();
    if (cols.size() != 8 + coords.size())
        throw InputError(fmt::format("{}: header has {} columns, expected {} (time, pelvis position and "
                                     "quaternion, {} coordinates)", path, cols.size(), 8 + coords.size(), coords.size()));
    for (std::size_t k = 0; k < coords.size(); ++k)
        if (cols[8 + k] != coords[k].name + "_rad")
            throw InputError(fmt::format("{}: column {} is '{}', expected '{}_rad'", path, 9 + k, cols[8 + k], coords[k].name));
    std::vector<ReferencePose> frames;
    std::vector<double> times;
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        std::stringstream ss(line);
        std::string c;
        std::vector<double> v;
        while (std::getline(ss, c, ',')) {
            char* end = nullptr;
            v.push_back(std::strtod(c.c_str(), &end));
            if (end == c.c_str() || !std::isfinite(v.back()))
                throw InputError(fmt::format("{}:{}: '{}' is not a number", path, lineNo, c));
        }
        if (v.size() != cols.size())
            throw InputError(fmt::format("{}:{}: {} values, expected {}", path, lineNo, v.size(), cols.size()));
        ReferencePose p;
        p.X_GP = Transform(rotationFromWxyz(v[4], v[5], v[6], v[7]), Vec3(v[1], v[2], v[3]));
        for (std::size_t k = 0; k < coords.size(); ++k) p.q[k] = v[8 + k];
        frames.push_back(p);
        times.push_back(v[0]);
    }
    if (frames.size() < 3) throw InputError(fmt::format("{}: expected at least 3 frames", path));
    ReferenceMotion m;
    m.m_coordinateNames.clear();
    for (const auto& c : coords) m.m_coordinateNames.push_back(c.name);
    // The table is already at the right height: finish() re-derives the same offset (zero).
    m.finish(system, std::move(frames), times[1] - times[0]);
    return m;
}

ReferenceMotion ReferenceMotion::withGaitScale(const HumanExoSystem& system, double strideScale, double cadenceScale,
                                               const std::string& what) const {
    for (const double v : {strideScale, cadenceScale})
        if (!(v >= 0.5 && v <= 1.5))
            throw InputError(fmt::format("{}: stride scale {}, cadence scale {}: expected each in [0.5, 1.5]", what,
                                         strideScale, cadenceScale));
    if (strideScale == 1.0 && cadenceScale == 1.0) return *this;
    std::vector<ReferencePose> frames = m_frames;
    ReferencePose closing = m_frames.front();  // the first pose one cycle on
    closing.X_GP.updP() += m_cycleAdvance;
    frames.push_back(closing);
    const Vec3 p0 = frames.front().X_GP.p();
    const Vec3 forward = m_cycleAdvance / m_cycleAdvance.norm();
    std::vector<int> hips;
    for (std::size_t k = 0; k < m_coordinateNames.size(); ++k)
        if (m_coordinateNames[k] == "hip_flexion_l" || m_coordinateNames[k] == "hip_flexion_r") hips.push_back(static_cast<int>(k));
    if (hips.size() != 2) throw InputError(fmt::format("{}: the reference has no hip_flexion_l/_r coordinates", what));
    for (const int k : hips) {
        double mean = 0;
        for (std::size_t i = 0; i + 1 < frames.size(); ++i) mean += frames[i].q[k];
        mean /= static_cast<double>(frames.size() - 1);
        for (auto& f : frames) f.q[k] = mean + strideScale * (f.q[k] - mean);
    }
    for (auto& f : frames) {
        const Vec3 d = f.X_GP.p() - p0;
        f.X_GP.updP() += (strideScale - 1.0) * SimTK::dot(d, forward) * forward;
    }
    ReferenceMotion m = *this;
    m.finish(system, std::move(frames), m_dt / cadenceScale);
    return m;
}

}  // namespace exoguard::model
