#include "model/inverse_dynamics.h"

#include <cmath>

using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vector;
using SimTK::Vector_;

namespace exoguard::model {

namespace {

// Mobility residual of the whole system with gravity and the given foot forces only.
Vector residual(const HumanExoSystem& sys, const State& s, const Vector& udot,
                const std::array<Vec3, 2>& F, const std::array<Vec3, 2>& cop) {
    const auto& matter = sys.getMatter();
    Vector_<SpatialVec> bodyForces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    const Vec3 g(0, -9.81, 0);
    for (int i = 0; i < sys.numBodies(); ++i) {
        const MobilizedBody& b = sys.getBody(i);
        b.applyForceToBodyPoint(s, b.getBodyMassCenterStation(s), b.getBodyMass(s) * g, bodyForces);
    }
    for (int side = 0; side < 2; ++side) {
        const MobilizedBody& foot = sys.getFoot(side);
        const Vec3 p_FCop = foot.findStationAtGroundPoint(s, cop[side]);
        foot.applyForceToBodyPoint(s, p_FCop, F[side], bodyForces);
    }
    Vector mobilityForces(s.getNU(), 0.0), res;
    matter.calcResidualForceIgnoringConstraints(s, mobilityForces, bodyForces, udot, res);
    return res;
}

}  // namespace

std::vector<InverseDynamicsSample> calcClipInverseDynamics(const HumanExoSystem& sys, const std::vector<ReferencePose>& poses,
                                                           double dt, double tol) {
    const int n = static_cast<int>(poses.size());
    State s = sys.makeDefaultState();
    const double r = sys.getConfig().contact.sphere_radius;
    const auto& spheres = sys.getHuman().contact_spheres;
    std::vector<InverseDynamicsSample> out(n);
    // Contact and COP of each foot per sample.
    for (int i = 0; i < n; ++i) {
        applyReferencePose(sys, poses[i], s);
        for (int side = 0; side < 2; ++side) {
            Vec3 sum(0);
            int k = 0;
            for (const auto& sp : spheres) {
                if (sp.body != (side == 0 ? "foot_l" : "foot_r")) continue;
                Vec3 c = sys.getFoot(side).findStationLocationInGround(s, Vec3(sp.p_BS[0], sp.p_BS[1], sp.p_BS[2]));
                if (c[1] - r < tol) {
                    c[1] = 0;
                    sum += c;
                    ++k;
                }
            }
            out[i].contact[side] = k > 0;
            out[i].p_GCop[side] = k > 0 ? sum / k : Vec3(0);
        }
    }
    // Share of the load on the left foot: 1 or 0 in single support; in double support a ramp over
    // the double-support interval towards the foot that stays.
    std::vector<double> shareL(n, 0.5);
    for (int i = 0; i < n; ++i) {
        const auto& c = out[i].contact;
        if (c[0] && !c[1]) shareL[i] = 1;
        else if (!c[0] && c[1]) shareL[i] = 0;
        else if (c[0] && c[1]) {
            int back = 0, fwd = 0;  // steps to the last single support before, and the next after
            while (back < n && out[(i - back + n) % n].contact[0] && out[(i - back + n) % n].contact[1]) ++back;
            while (fwd < n && out[(i + fwd) % n].contact[0] && out[(i + fwd) % n].contact[1]) ++fwd;
            const auto& before = out[(i - back + n) % n].contact;
            const auto& after = out[(i + fwd) % n].contact;
            const double a = static_cast<double>(back) / (back + fwd);
            const double startL = before[0] && !before[1] ? 1.0 : 0.0, endL = after[0] && !after[1] ? 1.0 : 0.0;
            shareL[i] = (1 - a) * startL + a * endL;
        }
    }
    for (int i = 0; i < n; ++i) {
        const ReferencePose& p = poses[i];
        const ReferencePose& a = poses[(i - 1 + n) % n];
        const ReferencePose& b = poses[(i + 1) % n];
        applyReferencePose(sys, p, s);
        // udot by central differences of the speeds (the pelvis: of its spatial velocity in G).
        Vector udot(s.getNU(), 0.0);
        State sa = s, sb = s;
        applyReferencePose(sys, a, sa);
        applyReferencePose(sys, b, sb);
        for (int k = 0; k < s.getNU(); ++k) udot[k] = (sb.getU()[k] - sa.getU()[k]) / (2 * dt);
        sys.getSystem().realize(s, Stage::Velocity);
        const std::array<Vec3, 2> zero{Vec3(0), Vec3(0)};
        const Vector r0 = residual(sys, s, udot, zero, out[i].p_GCop);
        const MobilizedBody& pelvis = sys.getPelvis();
        // The Free mobilizer's speeds are (w, v) in G: its residual is (moment, force) in G.
        const Vec3 Fneed(pelvis.getOneFromUPartition(s, 3, r0), pelvis.getOneFromUPartition(s, 4, r0),
                         pelvis.getOneFromUPartition(s, 5, r0));
        std::array<Vec3, 2> F{Vec3(0), Vec3(0)};
        if (out[i].contact[0] || out[i].contact[1]) {
            F[0] = shareL[i] * Fneed;
            F[1] = (1 - shareL[i]) * Fneed;
        }
        const Vector r1 = residual(sys, s, udot, F, out[i].p_GCop);
        auto& o = out[i];
        o.F_GFoot = F;
        o.M_GPelvisResidual = Vec3(pelvis.getOneFromUPartition(s, 0, r1), pelvis.getOneFromUPartition(s, 1, r1),
                                   pelvis.getOneFromUPartition(s, 2, r1));
        o.F_GPelvisResidual = Vec3(pelvis.getOneFromUPartition(s, 3, r1), pelvis.getOneFromUPartition(s, 4, r1),
                                   pelvis.getOneFromUPartition(s, 5, r1));
        // The residual is the generalized force the joints must supply.
        const auto& coords = sys.getCoordinates();
        for (int k = 0; k < HumanExoSystem::kNumActuated; ++k)
            o.tau[k] = sys.getMatter().getMobilizedBody(coords[k].mobod).getOneFromUPartition(s, coords[k].which, r1);
    }
    return out;
}

}  // namespace exoguard::model
