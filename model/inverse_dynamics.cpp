#include "model/inverse_dynamics.h"

#include <cmath>

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;
using SimTK::Vector;
using SimTK::Vector_;
using exoguard::model::JointCommand;

namespace exoguard::model {

namespace {

Vec3 pelvisAngles(const Rotation& R) {
    return R.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::XAxis,
                                                   SimTK::YAxis);
}

Rotation pelvisRotation(const Vec3& a) {
    Rotation R;
    R.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, a[0], SimTK::ZAxis, a[1], SimTK::XAxis, a[2],
                                          SimTK::YAxis);
    return R;
}

// Mobility residual of the whole system with gravity and the given foot forces only.
Vector residual(const HumanExoSystem& sys, const State& s, const Vector& udot, const std::array<Vec3, 2>& F,
                const std::array<Vec3, 2>& cop) {
    const auto& matter = sys.getMatter();
    Vector_<SpatialVec> bodyForces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    const Vec3 g(0, -9.81, 0);
    for (int i = 0; i < sys.numBodies(); ++i) {
        const MobilizedBody& b = sys.getBody(i);
        b.applyForceToBodyPoint(s, b.getBodyMassCenterStation(s), b.getBodyMass(s) * g, bodyForces);
    }
    for (int side = 0; side < 2; ++side) {
        const MobilizedBody& foot = sys.getFoot(side);
        foot.applyForceToBodyPoint(s, foot.findStationAtGroundPoint(s, cop[side]), F[side], bodyForces);
    }
    Vector mobilityForces(s.getNU(), 0.0), res;
    matter.calcResidualForceIgnoringConstraints(s, mobilityForces, bodyForces, udot, res);
    return res;
}

}  // namespace

double SmoothClip::Series::eval(double w, double t) const {
    double v = mean;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double x = (k + 1) * w * t;
        v += a[k] * std::cos(x) + b[k] * std::sin(x);
    }
    return v;
}

SmoothClip::SmoothClip(const ReferenceMotion& clip, int harmonics) : m_period(clip.getPeriod()) {
    const auto& frames = clip.getFrames();
    const int n = static_cast<int>(frames.size());
    const int N = std::min(harmonics, (n - 1) / 2);
    m_speedX = clip.getCycleAdvance()[0] / m_period;
    const double dt = clip.getFrameInterval();
    // Discrete Fourier coefficients of equally spaced samples over one period: truncating them is
    // the least-squares fit by N harmonics.
    auto fit = [&](auto&& value) {
        Series s;
        for (int i = 0; i < n; ++i) s.mean += value(i) / n;
        for (int k = 1; k <= N; ++k) {
            double a = 0, b = 0;
            for (int i = 0; i < n; ++i) {
                const double x = 2 * SimTK::Pi * k * i / n;
                a += 2.0 / n * value(i) * std::cos(x);
                b += 2.0 / n * value(i) * std::sin(x);
            }
            s.a.push_back(a);
            s.b.push_back(b);
        }
        return s;
    };
    for (int c = 0; c < HumanExoSystem::kNumActuated; ++c) m_q.push_back(fit([&](int i) { return frames[i].q[c]; }));
    // Unwrap-free: the pelvis angles stay far from +-pi in walking.
    for (int k = 0; k < 3; ++k) {
        m_angles[k] = fit([&](int i) { return pelvisAngles(frames[i].X_GP.R())[k]; });
        m_pos[k] = fit([&](int i) {
            const double v = frames[i].X_GP.p()[k];
            return k == 0 ? v - m_speedX * i * dt : v;
        });
    }
}

ReferencePose SmoothClip::pose(double t) const {
    const double w = 2 * SimTK::Pi / m_period, h = 1e-4;
    ReferencePose p;
    auto at = [&](double tt, Vec3& angles, Vec3& pos) {
        for (int k = 0; k < 3; ++k) {
            angles[k] = m_angles[k].eval(w, tt);
            pos[k] = m_pos[k].eval(w, tt) + (k == 0 ? m_speedX * tt : 0.0);
        }
    };
    Vec3 a0, p0, am, pm, ap, pp;
    at(t, a0, p0);
    at(t - h, am, pm);
    at(t + h, ap, pp);
    p.X_GP = Transform(pelvisRotation(a0), p0);
    const Rotation dR = pelvisRotation(ap) * ~pelvisRotation(am);
    const SimTK::Vec4 aa = dR.convertRotationToAngleAxis();
    p.V_GP = SpatialVec(aa[0] / (2 * h) * Vec3(aa[1], aa[2], aa[3]), (pp - pm) / (2 * h));
    for (int c = 0; c < HumanExoSystem::kNumActuated; ++c) {
        p.q[c] = m_q[c].eval(w, t);
        p.u[c] = (m_q[c].eval(w, t + h) - m_q[c].eval(w, t - h)) / (2 * h);
    }
    return p;
}

void SmoothClip::calcUDot(const HumanExoSystem& sys, double t, State& s, Vector& udot) const {
    const double h = 1e-3;
    applyReferencePose(sys, pose(t + h), s);
    const Vector up = s.getU();
    applyReferencePose(sys, pose(t - h), s);
    const Vector um = s.getU();
    udot = (up - um) / (2 * h);
}

std::array<double, HumanExoSystem::kNumActuated> calcJointMomentsOfSimulatedState(const HumanExoSystem& sys,
                                                                                  const State& state,
                                                                                  const Vector& udot) {
    // Silence the servos in a copy, then take every other force the system applies.
    State s = state;
    std::vector<JointCommand> off(HumanExoSystem::kNumActuated);
    sys.setJointCommands(s, off);
    const auto& mbs = sys.getSystem();
    mbs.realize(s, Stage::Dynamics);
    Vector res;
    sys.getMatter().calcResidualForceIgnoringConstraints(s, mbs.getMobilityForces(s, Stage::Dynamics),
                                                         mbs.getRigidBodyForces(s, Stage::Dynamics), udot, res);
    std::array<double, HumanExoSystem::kNumActuated> tau{};
    const auto& coords = sys.getCoordinates();
    for (int k = 0; k < HumanExoSystem::kNumActuated; ++k)
        tau[k] = sys.getMatter().getMobilizedBody(coords[k].mobod).getOneFromUPartition(s, coords[k].which, res);
    return tau;
}

std::vector<InverseDynamicsSample> calcClipInverseDynamics(const HumanExoSystem& sys, const SmoothClip& clip,
                                                           const std::vector<double>& times, double tol) {
    const int n = static_cast<int>(times.size());
    State s = sys.makeDefaultState();
    const double r = sys.getConfig().contact.sphere_radius;
    const auto& spheres = sys.getHuman().contact_spheres;
    std::vector<InverseDynamicsSample> out(n);
    std::vector<std::array<double, 2>> lowest(n);
    std::array<double, 2> footMin{SimTK::Infinity, SimTK::Infinity};
    std::vector<std::array<std::vector<Vec3>, 2>> sphereCentres(n);
    for (int i = 0; i < n; ++i) {
        applyReferencePose(sys, clip.pose(times[i]), s);
        for (int side = 0; side < 2; ++side) {
            lowest[i][side] = SimTK::Infinity;
            for (const auto& sp : spheres) {
                if (sp.body != (side == 0 ? "foot_l" : "foot_r")) continue;
                const Vec3 c = sys.getFoot(side).findStationLocationInGround(s, Vec3(sp.p_BS[0], sp.p_BS[1], sp.p_BS[2]));
                sphereCentres[i][side].push_back(c);
                lowest[i][side] = std::min(lowest[i][side], c[1] - r);
            }
            footMin[side] = std::min(footMin[side], lowest[i][side]);
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int side = 0; side < 2; ++side) {
            const bool touching = lowest[i][side] < tol;
            Vec3 sum(0);
            int k = 0;
            for (Vec3 c : sphereCentres[i][side])
                if (c[1] - r < lowest[i][side] + 0.5 * tol) {  // the spheres near the ground carry the load
                    c[1] = 0;
                    sum += c;
                    ++k;
                }
            out[i].contact[side] = touching;
            out[i].p_GCop[side] = sum / std::max(k, 1);
        }
        if (!out[i].contact[0] && !out[i].contact[1])  // never in flight: walking, the lower foot bears
            out[i].contact[lowest[i][0] - footMin[0] < lowest[i][1] - footMin[1] ? 0 : 1] = true;
    }
    // Share of the load on the left foot: 1 or 0 in single support; in double support a ramp over
    // the double-support interval towards the foot that stays.
    std::vector<double> shareL(n, 0.5);
    for (int i = 0; i < n; ++i) {
        const auto& c = out[i].contact;
        if (c[0] && !c[1]) shareL[i] = 1;
        else if (!c[0] && c[1]) shareL[i] = 0;
        else {
            int back = 0, fwd = 0;
            while (back < n && out[(i - back + n) % n].contact[0] && out[(i - back + n) % n].contact[1]) ++back;
            while (fwd < n && out[(i + fwd) % n].contact[0] && out[(i + fwd) % n].contact[1]) ++fwd;
            const auto& before = out[(i - back + n) % n].contact;
            const auto& after = out[(i + fwd) % n].contact;
            const double a = static_cast<double>(back) / (back + fwd);
            const double startL = before[0] && !before[1] ? 1.0 : 0.0, endL = after[0] && !after[1] ? 1.0 : 0.0;
            shareL[i] = (1 - a) * startL + a * endL;
        }
    }
    Vector udot;
    State scratch = s;
    for (int i = 0; i < n; ++i) {
        clip.calcUDot(sys, times[i], scratch, udot);
        applyReferencePose(sys, clip.pose(times[i]), s);
        const std::array<Vec3, 2> zero{Vec3(0), Vec3(0)};
        const Vector r0 = residual(sys, s, udot, zero, out[i].p_GCop);
        const MobilizedBody& pelvis = sys.getPelvis();
        // The Free mobilizer's speeds are (w, v) in G: its residual is (moment, force) in G.
        auto part = [&](const Vector& v, int k) { return pelvis.getOneFromUPartition(s, k, v); };
        const Vec3 Fneed(part(r0, 3), part(r0, 4), part(r0, 5));
        const std::array<Vec3, 2> F{shareL[i] * Fneed, (1 - shareL[i]) * Fneed};
        const Vector r1 = residual(sys, s, udot, F, out[i].p_GCop);
        auto& o = out[i];
        o.F_GFoot = F;
        o.M_GPelvisResidual = Vec3(part(r1, 0), part(r1, 1), part(r1, 2));
        o.F_GPelvisResidual = Vec3(part(r1, 3), part(r1, 4), part(r1, 5));
        const auto& coords = sys.getCoordinates();
        for (int k = 0; k < HumanExoSystem::kNumActuated; ++k)
            o.tau[k] = sys.getMatter().getMobilizedBody(coords[k].mobod).getOneFromUPartition(s, coords[k].which, r1);
    }
    return out;
}

}  // namespace exoguard::model
