#include "model/human_exo_system.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "config/input_error.h"
#include "model/physiological_actuation.h"

using SimTK::AbstractValue; using SimTK::Body; using SimTK::CPodes; using SimTK::CPodesIntegrator;
using SimTK::ConstrainedBodyIndex; using SimTK::Constraint; using SimTK::DiscreteVariableIndex;
using SimTK::Force; using SimTK::GeneralForceSubsystem; using SimTK::Inertia; using SimTK::Infinity;
using SimTK::Integrator; using SimTK::MassProperties; using SimTK::Mat33; using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex; using SimTK::MobilizerQIndex; using SimTK::MobilizerUIndex;
using SimTK::MultibodySystem; using SimTK::NaN; using SimTK::Pi; using SimTK::Real; using SimTK::Rotation;
using SimTK::RungeKuttaMersonIntegrator; using SimTK::SemiExplicitEulerIntegrator;
using SimTK::SimbodyMatterSubsystem; using SimTK::SmoothSphereHalfSpaceForce; using SimTK::SpatialVec;
using SimTK::Stage; using SimTK::State; using SimTK::Transform; using SimTK::UnitVec3; using SimTK::Value;
using SimTK::Vec3; using SimTK::Vector; using SimTK::Vector_; using SimTK::XAxis; using SimTK::YAxis;
using SimTK::ZAxis;

namespace exoguard::model {

namespace {

Vec3 toVec3(const Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

// Rotation whose columns are the mobilizer's axes expressed in the parent: Gimbal rotates about
// its x, y, z in turn (body-fixed), Universal about x then y, Pin about z.
Rotation mobilizerFrame(const BodyDescription& b) {
    const auto& c = b.coordinates;
    switch (b.joint) {
        case JointType::Gimbal:
        case JointType::Universal: {
            Vec3 a1 = toVec3(c[0].axis), a2 = toVec3(c[1].axis);
            Vec3 a3 = cross(a1, a2);
            if (b.joint == JointType::Gimbal && (a3 - toVec3(c[2].axis)).norm() > 1e-9)
                throw InputError(fmt::format("body '{}': the third axis of '{}' must be axis1 x axis2 "
                                             "(a right-handed body-fixed sequence)", b.name, c[2].name));
            Mat33 m;
            m.col(0) = a1;
            m.col(1) = a2;
            m.col(2) = a3;
            return Rotation(m, true);
        }
        case JointType::Pin: return Rotation(UnitVec3(toVec3(c[0].axis)), ZAxis);
        default: return Rotation();
    }
}

constexpr int kCommandFields = 6;  // q_target, u_target, kp, kd, tau_ff, tau_max
// Without an exo the "encoders" read the human hips, in the exo actuators' order.
constexpr const char* kHumanHipAxes[4] = {"hip_flexion_l", "hip_flexion_r", "hip_adduction_l", "hip_adduction_r"};

}  // namespace

// The joints' own forces, one Force element for all 23 actuated coordinates. For each, in this
// order: passive damping -c u; the compliant limit (Simbody's MobilityLinearStop law,
// f = -k x (1 + d qdot) past a bound, never pulling); the servo command; passive stiffness -k q.
// The servo's commands are a discrete state variable (so snapshots hold them) and it is evaluated
// at every integrator stage: holding a torque over the 2 ms control interval instead made the
// light foot's PD unstable with 0.5 ms sub-steps.
//
// Why one element and not Simbody's MobilityLinearDamper / Spring / Stop: their 48 elements cost
// the force subsystem a virtual call, a state lookup and a parameter fetch each per evaluation.
// The terms are summed in the order Simbody's force loop added the separate elements (created in
// that order, the servo last; the springs, position-only, from a cache added after the others),
// so the generalized forces are bitwise the same (bench/README.md, "The lean step").
class HumanExoSystem::JointForcesImpl : public Force::Custom::Implementation {
public:
    using Passive = HumanExoSystem::JointPassive;
    // `physiological`: the actuation of a young or older person (not owned; null: the paper's
    // ideal servo).
    JointForcesImpl(const GeneralForceSubsystem& forces, const SimbodyMatterSubsystem& matter,
                    std::vector<CoordinateHandle> coords, std::vector<Passive> passive,
                    const PhysiologicalActuation* physiological)
        : m_forces(forces), m_matter(matter), m_coords(std::move(coords)), m_passive(std::move(passive)),
          m_phys(physiological) {}

    void realizeTopology(State& state) const override {
        Vector init(kCommandFields * static_cast<int>(m_coords.size()), 0.0);
        for (std::size_t i = 0; i < m_coords.size(); ++i) init[kCommandFields * i + 5] = 1e4;
        m_index = m_forces.allocateDiscreteVariable(state, Stage::Dynamics, new Value<Vector>(init));
        if (m_phys)
            m_physIndex = m_forces.allocateDiscreteVariable(state, Stage::Dynamics,
                                                            new Value<Vector>(m_phys->makeInitialState()));
    }
    const PhysiologicalActuation* physiological() const { return m_phys; }
    const Vector& getPhysState(const State& s) const {
        return Value<Vector>::downcast(m_forces.getDiscreteVariable(s, m_physIndex)).get();
    }
    Vector& updPhysState(State& s) const {
        return Value<Vector>::updDowncast(m_forces.updDiscreteVariable(s, m_physIndex)).upd();
    }
    // At a control instant: the physiological person's record and excitations (no-op for paper).
    void updatePhysiological(State& s) const {
        if (!m_phys) return;
        double q[kNumCoords], u[kNumCoords];
        for (int i = 0; i < static_cast<int>(m_coords.size()); ++i) {
            q[i] = s.getQ()[m_qIndex[i]];
            u[i] = s.getU()[m_uIndex[i]];
        }
        const Vector c = getCommands(s);  // a copy: updPhysState may move the State's storage
        m_phys->update(s.getTime(), q, u, &c[0], updPhysState(s));
    }
    void restartPhysiological(State& s) const {
        if (m_phys) PhysiologicalActuation::restart(updPhysState(s));
    }
    // The coordinates' slots in q and u are fixed once the model is: look them up once.
    void realizeInstance(const State& state) const override {
        m_qIndex.resize(m_coords.size());
        m_uIndex.resize(m_coords.size());
        for (std::size_t i = 0; i < m_coords.size(); ++i) {
            const MobilizedBody& mb = m_matter.getMobilizedBody(m_coords[i].mobod);
            m_qIndex[i] = mb.getFirstQIndex(state) + m_coords[i].which;
            m_uIndex[i] = mb.getFirstUIndex(state) + m_coords[i].which;
        }
    }
    const Vector& getCommands(const State& s) const {
        return Value<Vector>::downcast(m_forces.getDiscreteVariable(s, m_index)).get();
    }
    Vector& updCommands(State& s) const {
        return Value<Vector>::updDowncast(m_forces.updDiscreteVariable(s, m_index)).upd();
    }
    static double servoUnclamped(const Vector& c, int i, double q, double u) {
        const int k = kCommandFields * i;
        return c[k + 2] * (c[k] - q) + c[k + 3] * (c[k + 1] - u) + c[k + 4];
    }
    static double servo(const Vector& c, int i, double q, double u) {
        const int k = kCommandFields * i;
        return std::clamp(servoUnclamped(c, i, q, u), -c[k + 5], c[k + 5]);
    }
    // -d f/d u of each coordinate's terms (HumanExoSystem::linearizeDamping): the damper, the
    // servo's rate gain while it is not saturated, and the stop's dissipation while it pushes back.
    void linearize(const State& s, VelocityDamping& out) const {
        const Vector& c = getCommands(s);
        const Vector &q = s.getQ(), &u = s.getU(), &qdot = s.getQDot();
        for (int i = 0; i < static_cast<int>(m_coords.size()); ++i) {
            const Passive& p = m_passive[i];
            const double qi = q[m_qIndex[i]], ui = u[m_uIndex[i]];
            const int k = kCommandFields * i;
            double d = std::max(0.0, p.damping);
            if (m_phys) {
                double dtau_du = 0;
                m_phys->torque(getPhysState(s), i, s.getTime(), qi, ui, &dtau_du);
                d += std::max(0.0, -dtau_du);
            } else if (std::abs(servoUnclamped(c, i, qi, ui)) < c[k + 5]) {
                d += std::max(0.0, c[k + 3]);
            }
            if (p.stop_k > 0 && p.stop_d > 0) {  // -k x (1 +- d qdot), never pulling
                const double x = qi > p.high ? qi - p.high : qi < p.low ? qi - p.low : 0.0;
                const double qd = qdot[m_qIndex[i]];
                const double f = x > 0 ? -(p.stop_k * x * (1 + p.stop_d * qd)) : -(p.stop_k * x * (1 - p.stop_d * qd));
                if ((x > 0 && f < 0) || (x < 0 && f > 0)) d += p.stop_k * std::abs(x) * p.stop_d;
            }
            if (d > 0) out.mobilities.push_back({m_uIndex[i], d});
        }
    }
    double torque(const State& s, int i) const {  // the servo's alone
        if (m_phys) return m_phys->torque(getPhysState(s), i, s.getTime(), s.getQ()[m_qIndex[i]], s.getU()[m_uIndex[i]]);
        return servo(getCommands(s), i, s.getQ()[m_qIndex[i]], s.getU()[m_uIndex[i]]);
    }
    // The damper and the limit stop (velocity-dependent), and the spring (position only).
    static double dampingAndStop(const Passive& p, double qi, double ui, double qdoti) {
        double f = 0;
        if (p.damping > 0) f += -p.damping * ui;
        if (p.stop_k > 0) {
            const double qd = p.stop_d != 0 ? qdoti : 0.0;
            if (qi > p.high) f += std::min(0.0, -(p.stop_k * (qi - p.high) * (1 + p.stop_d * qd)));
            else if (qi < p.low) f += std::max(0.0, -(p.stop_k * (qi - p.low) * (1 - p.stop_d * qd)));
        }
        return f;
    }
    static double spring(const Passive& p, double qi) {
        return p.stiffness > 0 ? -p.stiffness * (qi - 0.0) : 0.0;  // as MobilityLinearSpring, q0 = 0
    }
    double passiveTorque(const State& s, int i) const {  // everything but the servo
        const Passive& p = m_passive[i];
        const double qi = s.getQ()[m_qIndex[i]];
        return dampingAndStop(p, qi, s.getU()[m_uIndex[i]], s.getQDot()[m_qIndex[i]]) + spring(p, qi);
    }
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const override {
        const Vector& c = getCommands(s);
        const Vector &q = s.getQ(), &u = s.getU(), &qdot = s.getQDot();
        const Vector* phys = m_phys ? &getPhysState(s) : nullptr;
        const PhysiologicalActuation::Decay decay = phys ? m_phys->decayAt(*phys, s.getTime()) : PhysiologicalActuation::Decay{};
        for (int i = 0; i < static_cast<int>(m_coords.size()); ++i) {
            const Passive& p = m_passive[i];
            const double qi = q[m_qIndex[i]], ui = u[m_uIndex[i]];
            double f = dampingAndStop(p, qi, ui, qdot[m_qIndex[i]]);
            f += phys ? m_phys->torque(*phys, i, decay, qi, ui) : servo(c, i, qi, ui);
            // Last: Simbody computed the (position-only) springs into a cache it added after the
            // velocity-dependent forces (this order keeps every trajectory bit for bit).
            if (p.stiffness > 0) f += spring(p, qi);
            mobilityForces[m_uIndex[i]] += f;
        }
    }
    Real calcPotentialEnergy(const State& s) const override {
        double e = 0;
        for (std::size_t i = 0; i < m_coords.size(); ++i) {
            const Passive& p = m_passive[i];
            const double qi = s.getQ()[m_qIndex[i]];
            if (p.stiffness > 0) e += 0.5 * p.stiffness * qi * qi;
            if (p.stop_k > 0) {
                const double x = qi > p.high ? qi - p.high : qi < p.low ? qi - p.low : 0.0;
                e += 0.5 * p.stop_k * x * x;
            }
        }
        return e;
    }

private:
    const GeneralForceSubsystem& m_forces;
    const SimbodyMatterSubsystem& m_matter;
    std::vector<CoordinateHandle> m_coords;
    std::vector<Passive> m_passive;
    const PhysiologicalActuation* m_phys = nullptr;
    static constexpr int kNumCoords = HumanExoSystem::kNumActuated;
    mutable DiscreteVariableIndex m_index;
    mutable DiscreteVariableIndex m_physIndex;
    mutable std::vector<int> m_qIndex;  // slots in the State's q and u
    mutable std::vector<int> m_uIndex;
};

HumanExoSystem::HumanExoSystem(HumanDescription human, ModelConfig config)
    : m_human(std::move(human)), m_config(std::move(config)), m_matter(m_system), m_forces(m_system) {
    validate(m_config);
    m_matter.setShowDefaultGeometry(false);
    Force::Gravity(m_forces, m_matter, -YAxis, 9.81);
    m_discrete = Force::DiscreteForces(m_forces, m_matter);
    buildHuman();
    buildExo();
    if (m_config.human.profile != HumanProfile::Paper) {
        std::vector<std::string> names;
        for (const auto& c : m_coords) names.push_back(c.name);
        m_stature = calcStatureAtZeroPose();
        const double height = m_config.human.height > 0 ? m_config.human.height : m_stature;
        m_physiological = std::make_unique<PhysiologicalActuation>(
            loadNeuromuscularProfile(m_config.human.profile, m_config.human.sex, m_humanMass, height, names),
            m_config.integrator.control_interval);
    }
    m_servo = new JointForcesImpl(m_forces, m_matter, m_coords, m_passive, m_physiological.get());
    m_servoForce = Force::Custom(m_forces, m_servo);
    m_system.realizeTopology();
    m_defaultState = m_system.getDefaultState();
    m_system.realizeModel(m_defaultState);
    m_system.realize(m_defaultState, Stage::Instance);
}

HumanExoSystem::~HumanExoSystem() = default;

void HumanExoSystem::buildHuman() {
    const auto& cfg = m_config;
    for (const auto& b : m_human.bodies) {
        const Vec3 com = toVec3(b.p_BCom);
        const Vec3d I = boxInertia(b.mass, b.inertia_box);
        // MassProperties wants the inertia about the body origin (DEPENDENCY_NOTES).
        Body::Rigid body(MassProperties(b.mass, com, Inertia(Vec3(I[0], I[1], I[2])).shiftFromMassCenter(com, b.mass)));
        m_humanMass += b.mass;
        MobilizedBody& parent = b.parent == "ground" ? m_matter.updGround()
                                                     : m_bodies[m_human.findBody(b.parent)];
        const Rotation R_PF = mobilizerFrame(b);
        const Transform X_PF(R_PF, toVec3(b.p_PJ)), X_BM(R_PF, Vec3(0));
        MobilizedBody mb;
        switch (b.joint) {
            case JointType::Free: mb = MobilizedBody::Free(m_matter.updGround(), Transform(), body, Transform()); break;
            case JointType::Gimbal: mb = MobilizedBody::Gimbal(parent, X_PF, body, X_BM); break;
            case JointType::Universal: mb = MobilizedBody::Universal(parent, X_PF, body, X_BM); break;
            case JointType::Pin: mb = MobilizedBody::Pin(parent, X_PF, body, X_BM); break;
            case JointType::Weld: mb = MobilizedBody::Weld(parent, X_PF, body, X_BM); break;
        }
        for (int k = 0; k < static_cast<int>(b.coordinates.size()); ++k) {
            const auto& c = b.coordinates[k];
            m_coords.push_back({c.name, mb.getMobilizedBodyIndex(), k, c.range_low, c.range_high});
            // Applied by the joint force element (JointForcesImpl), with the servo.
            JointPassive p;
            if (c.damping > 0 && cfg.limits.joint_damping) p.damping = c.damping;
            if (c.stiffness > 0) p.stiffness = c.stiffness;
            if (cfg.limits.enabled && cfg.limits.stiffness > 0) {
                p.stop_k = cfg.limits.stiffness;
                p.stop_d = cfg.limits.dissipation;
                p.low = c.range_low;
                p.high = c.range_high;
            }
            m_passive.push_back(p);
        }
        m_bodies.push_back(mb);
    }
    if (static_cast<int>(m_coords.size()) != kNumActuated)
        throw InputError(fmt::format("{}: the model has {} coordinates besides the root; ExoGuard's "
                                     "policies need the {} of docs/notation.md", m_human.file,
                                     m_coords.size(), kNumActuated));
    m_footL = getBody("foot_l");
    m_footR = getBody("foot_r");
    m_thighs = {getBody("thigh_l"), getBody("thigh_r")};

    const auto& cc = cfg.contact;
    for (const auto& sd : m_human.contact_spheres) {
        const MobilizedBody& mb = m_bodies[m_human.findBody(sd.body)];
        const int foot = sd.body == "foot_l" ? 0 : sd.body == "foot_r" ? 1 : -1;
        if (foot < 0)
            throw InputError(fmt::format("{}: contact sphere '{}' is on '{}': only foot_l and foot_r carry "
                                         "contact spheres", m_human.file, sd.name, sd.body));
        if (!cc.enabled) {  // keep the geometry (standing height, support) without the force
            m_spheres.push_back({SimTK::Force(), foot, mb.getMobilizedBodyIndex(), toVec3(sd.p_BS)});
            continue;
        }
        SmoothSphereHalfSpaceForce f(m_forces);
        f.setStiffness(cc.stiffness);
        f.setDissipation(cc.dissipation);
        f.setStaticFriction(cc.static_friction);
        f.setDynamicFriction(cc.dynamic_friction);
        f.setViscousFriction(cc.viscous_friction);
        f.setTransitionVelocity(cc.transition_velocity);
        f.setContactSphereBody(mb);
        f.setContactSphereLocationInBody(toVec3(sd.p_BS));
        f.setContactSphereRadius(cc.sphere_radius);
        f.setContactHalfSpaceBody(m_matter.Ground());
        // The half-space is "inside" for x > 0 of its frame: x must point down for a y-up ground.
        f.setContactHalfSpaceFrame(Transform(Rotation(-0.5 * Pi, ZAxis), Vec3(0)));
        m_spheres.push_back({f, foot, mb.getMobilizedBodyIndex(), toVec3(sd.p_BS)});
    }
    // Fall sentinels: each non-foot body's joint and its distal end (the child's joint, or for a
    // body without children the point as far beyond the COM as the COM is from the joint). The
    // inertia boxes are not used: they overlap the next segment (the shank's reaches below the
    // ankle).
    for (std::size_t i = 0; i < m_human.bodies.size(); ++i) {
        const auto& b = m_human.bodies[i];
        if (b.name == "foot_l" || b.name == "foot_r") continue;
        const MobilizedBodyIndex mbx = m_bodies[i].getMobilizedBodyIndex();
        m_fallSentinels.push_back({mbx, Vec3(0)});
        bool hasChild = false;
        for (const auto& c : m_human.bodies)
            if (c.parent == b.name) {
                m_fallSentinels.push_back({mbx, toVec3(c.p_PJ)});
                hasChild = true;
            }
        if (!hasChild) m_fallSentinels.push_back({mbx, 2.0 * toVec3(b.p_BCom)});
    }
}

void HumanExoSystem::buildExo() {
    const ExoConfig& e = m_config.exo;
    if (e.variant == ExoVariant::None) return;
    MobilizedBody& pelvis = m_bodies.front();
    const Vec3 frameCom = toVec3(e.p_PFrameCom);
    const Vec3d If = boxInertia(e.frame_mass, e.frame_box);
    Body::Rigid frameBody(MassProperties(e.frame_mass, frameCom,
                                         Inertia(Vec3(If[0], If[1], If[2])).shiftFromMassCenter(frameCom, e.frame_mass)));
    // The frame's origin coincides with the pelvis origin, so the anchor frames are identities.
    if (e.anchor == PelvisAnchor::WeldConstraint) {
        m_exoFrame = MobilizedBody::Free(m_matter.updGround(), Transform(), frameBody, Transform());
        m_exoConstraints.push_back(Constraint::Weld(pelvis, Transform(), m_exoFrame, Transform()));
        m_numConstraintEquations += 6;
    } else {
        m_exoFrame = MobilizedBody::Weld(pelvis, Transform(), frameBody, Transform());
    }
    m_exoMass = e.frame_mass;
    for (int side = 0; side < 2; ++side) {
        const BodyDescription& thigh = m_human.bodies[m_human.findBody(side == 0 ? "thigh_l" : "thigh_r")];
        const Vec3 p_PHjc = toVec3(thigh.p_PJ);
        const double lateral = side == 0 ? -1.0 : 1.0;  // -z is left
        const Vec3 linkCom(0, -e.cuff_distance, lateral * e.link_lateral_offset);
        const double L = 2 * e.cuff_distance;
        const Vec3d Il = boxInertia(e.link_mass, {0.04, L, 0.04});
        Body::Rigid linkBody(MassProperties(e.link_mass, linkCom,
                                            Inertia(Vec3(Il[0], Il[1], Il[2])).shiftFromMassCenter(linkCom, e.link_mass)));
        // The link pivots about the human hip centre (an aligned exo joint): flexion about +z,
        // and for the frontal variant adduction about +x (right) / -x (left), as the human hip.
        MobilizedBody link;
        const Vec3 p_KCuff(0, -e.cuff_distance, 0), p_TCuff(0, -e.cuff_distance, 0);
        if (e.variant == ExoVariant::Sagittal) {
            link = MobilizedBody::Pin(m_exoFrame, Transform(p_PHjc), linkBody, Transform());
            // The cuff point on the thigh stays in the link's plane spanned by the pin axis and
            // the link: one equation, which fixes the link's one DoF; the thigh keeps its three.
            m_exoConstraints.push_back(Constraint::PointInPlane(link, UnitVec3(XAxis), 0.0, m_thighs[side], p_TCuff));
            m_numConstraintEquations += 1;
        } else {
            Mat33 m;
            m.col(0) = Vec3(0, 0, 1);
            m.col(1) = Vec3(lateral, 0, 0);
            m.col(2) = cross(Vec3(0, 0, 1), Vec3(lateral, 0, 0));
            const Rotation R(m, true);
            link = MobilizedBody::Universal(m_exoFrame, Transform(R, p_PHjc), linkBody, Transform(R, Vec3(0)));
            // The cuff point stays on the link's axis: two equations for the link's two DoF.
            m_exoConstraints.push_back(Constraint::PointOnLine(link, UnitVec3(-YAxis), p_KCuff, m_thighs[side], p_TCuff));
            m_numConstraintEquations += 2;
        }
        m_exoLinks[side] = link;
        m_exoMass += e.link_mass;
    }
}

int HumanExoSystem::findCoordinate(const std::string& name) const {
    for (std::size_t i = 0; i < m_coords.size(); ++i)
        if (m_coords[i].name == name) return static_cast<int>(i);
    return -1;
}

const MobilizedBody& HumanExoSystem::getBody(const std::string& name) const {
    const int i = m_human.findBody(name);
    if (i < 0) throw std::out_of_range("no human body named '" + name + "'");
    return m_bodies[i];
}

SimTK::State HumanExoSystem::makeDefaultState() const {
    State s = m_defaultState;
    std::vector<double> q(kNumActuated, 0.0), zeros(kNumActuated, 0.0);
    setHumanState(s, Transform(Vec3(0, 1.0, 0)), SpatialVec(Vec3(0), Vec3(0)), q.data(), zeros.data());
    // Lean the upright body forward about the ankles, feet flat, until the COM is above the middle
    // of the contact spheres: upright, the COM is only 2.5 cm in front of the heel spheres and
    // the model tips backwards under any PD.
    const Vec3 com = calcHumanComPosition(s);
    const Vec3 p_GAnkle = m_footL.getBodyOriginLocation(s);
    double supportX = 0;
    for (const auto& sp : m_spheres) supportX += m_matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.p_BS)[0];
    supportX /= static_cast<double>(m_spheres.size());
    const double lean = std::atan2(supportX - com[0], com[1] - p_GAnkle[1]);
    q[findCoordinate("ankle_dorsiflexion_l")] = lean;
    q[findCoordinate("ankle_dorsiflexion_r")] = lean;
    const Rotation R_lean(-lean, ZAxis);
    const Vec3 p_AnkleP = getPelvis().getBodyOriginLocation(s) - Vec3(0, p_GAnkle[1], 0);
    Transform X_GP(R_lean, R_lean * p_AnkleP + Vec3(0, p_GAnkle[1], 0));
    setHumanState(s, X_GP, SpatialVec(Vec3(0), Vec3(0)), q.data(), zeros.data());
    // Stand on the ground with the spheres ~2.3 mm deep (the static penetration under body weight).
    X_GP.updP()[1] = calcStandingPelvisHeight(s) - 0.0023;
    setHumanState(s, X_GP, SpatialVec(Vec3(0), Vec3(0)), q.data(), zeros.data());
    return s;
}

void HumanExoSystem::setHumanState(State& s, const Transform& X_GP, const SpatialVec& V_GP, const double* q,
                                   const double* u) const {
    getPelvis().setQToFitTransform(s, X_GP);
    getPelvis().setUToFitVelocity(s, V_GP);
    for (int i = 0; i < kNumActuated; ++i) {
        const auto& h = m_coords[i];
        m_matter.getMobilizedBody(h.mobod).setOneQ(s, h.which, q[i]);
        m_matter.getMobilizedBody(h.mobod).setOneU(s, h.which, u[i]);
    }
    m_servo->restartPhysiological(s);  // the reflex history is of another motion
    assembleExo(s);
}

void HumanExoSystem::assembleExo(State& s) const {
    if (!hasExo()) {
        m_system.realize(s, Stage::Velocity);
        return;
    }
    m_system.realize(s, Stage::Position);
    if (m_config.exo.anchor == PelvisAnchor::WeldConstraint) {
        m_exoFrame.setQToFitTransform(s, getPelvis().getBodyTransform(s));
        m_system.realize(s, Stage::Position);
    }
    // Link angles from the cuff point direction in the frame: closed form, then projection.
    double angles[2][2] = {{0, 0}, {0, 0}};
    for (int side = 0; side < 2; ++side) {
        const Transform& X_GE = m_exoFrame.getBodyTransform(s);
        const Vec3 p_GCuff = m_thighs[side].findStationLocationInGround(s, Vec3(0, -m_config.exo.cuff_distance, 0));
        const Vec3 p_GHjc = m_thighs[side].getBodyOriginLocation(s);
        const Vec3 d_E = ~X_GE.R() * (p_GCuff - p_GHjc);  // hip-to-cuff in the frame
        const double lateral = side == 0 ? -1.0 : 1.0;
        angles[side][0] = std::atan2(d_E[0], -d_E[1]);                                  // flexion
        angles[side][1] = std::atan2(-lateral * d_E[2], std::hypot(d_E[0], d_E[1]));     // adduction
    }
    for (int side = 0; side < 2; ++side) {
        m_exoLinks[side].setOneQ(s, 0, angles[side][0]);
        if (m_config.exo.variant == ExoVariant::SagittalFrontal) m_exoLinks[side].setOneQ(s, 1, angles[side][1]);
    }
    m_system.realize(s, Stage::Position);
    m_system.projectQ(s, m_config.integrator.constraint_tolerance * 0.1);
    // Speeds: the exo follows the human, whose speeds are as given. A plain projectU would not do:
    // it is a least-squares change of all speeds, so exo speeds left at zero would slow the person
    // (a 0.97 m/s walking start began at 0.28 m/s, and the walkers fell in 1.1 s; session 7).
    m_system.realize(s, Stage::Velocity);
    if (m_config.exo.anchor == PelvisAnchor::WeldConstraint)
        m_exoFrame.setUToFitVelocity(s, getPelvis().getBodyVelocity(s));
    solveExoLinkSpeeds(s);
    m_system.projectU(s, m_config.integrator.constraint_tolerance * 0.1);  // round-off only
    m_system.realize(s, Stage::Velocity);
}

void HumanExoSystem::solveExoLinkSpeeds(State& s) const {
    // The velocity constraint errors are linear in the link speeds x, e(x) = e0 + J x: columns of
    // J by unit speeds, then the least-squares x (J is full column rank: each link DoF has its cuff
    // equation).
    std::vector<std::pair<const MobilizedBody*, int>> linkU;
    for (const MobilizedBody& link : m_exoLinks)
        for (int k = 0; k < link.getNumU(s); ++k) linkU.emplace_back(&link, k);
    auto errors = [&]() {
        m_system.realize(s, Stage::Velocity);
        return Vector(s.getUErr());
    };
    for (const auto& [mb, k] : linkU) mb->setOneU(s, k, 0.0);
    const Vector e0 = errors();
    SimTK::Matrix J(e0.size(), static_cast<int>(linkU.size()));
    for (int j = 0; j < static_cast<int>(linkU.size()); ++j) {
        linkU[j].first->setOneU(s, linkU[j].second, 1.0);
        J(j) = errors() - e0;
        linkU[j].first->setOneU(s, linkU[j].second, 0.0);
    }
    Vector x;
    SimTK::FactorQTZ(J).solve(Vector(-e0), x);
    for (int j = 0; j < static_cast<int>(linkU.size()); ++j) linkU[j].first->setOneU(s, linkU[j].second, x[j]);
    m_system.realize(s, Stage::Velocity);
}

void HumanExoSystem::getCoordinateValues(const State& s, double* q) const {
    for (int i = 0; i < kNumActuated; ++i) q[i] = m_matter.getMobilizedBody(m_coords[i].mobod).getOneQ(s, m_coords[i].which);
}

void HumanExoSystem::getCoordinateSpeeds(const State& s, double* u) const {
    for (int i = 0; i < kNumActuated; ++i) u[i] = m_matter.getMobilizedBody(m_coords[i].mobod).getOneU(s, m_coords[i].which);
}

double HumanExoSystem::calcStandingPelvisHeight(const State& s) const {
    m_system.realize(s, Stage::Position);
    double lowest = Infinity;
    for (const auto& sp : m_spheres) {
        const Vec3 p = m_matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.p_BS);
        lowest = std::min(lowest, p[1] - m_config.contact.sphere_radius);
    }
    return getPelvis().getBodyOriginLocation(s)[1] - lowest;
}

double HumanExoSystem::calcStatureAtZeroPose() const {
    // Every body frame is parallel to G at the zero pose (docs/notation.md): heights add up.
    std::vector<double> y(m_human.bodies.size(), 0.0);
    double top = -Infinity, bottom = Infinity;
    for (std::size_t i = 0; i < m_human.bodies.size(); ++i) {
        const auto& b = m_human.bodies[i];
        if (b.parent != "ground") y[i] = y[m_human.findBody(b.parent)] + b.p_PJ[1];
        top = std::max(top, y[i] + b.p_BCom[1] + 0.5 * b.inertia_box[1]);
    }
    for (const auto& sd : m_human.contact_spheres)
        bottom = std::min(bottom, y[m_human.findBody(sd.body)] + sd.p_BS[1] - m_config.contact.sphere_radius);
    return top - bottom;
}

double HumanExoSystem::getStature() const { return m_stature > 0 ? m_stature : calcStatureAtZeroPose(); }

const PhysiologicalActuation* HumanExoSystem::getPhysiologicalActuation() const { return m_physiological.get(); }

void HumanExoSystem::restartPhysiology(State& s) const { m_servo->restartPhysiological(s); }

void HumanExoSystem::setJointCommands(State& s, const std::vector<JointCommand>& commands) const {
    if (static_cast<int>(commands.size()) != kNumActuated)
        throw std::invalid_argument(fmt::format("setJointCommands: {} commands, expected {}", commands.size(), kNumActuated));
    Vector& c = m_servo->updCommands(s);
    for (int i = 0; i < kNumActuated; ++i) {
        const JointCommand& j = commands[i];
        const int k = kCommandFields * i;
        c[k] = j.q_target;
        c[k + 1] = j.u_target;
        c[k + 2] = j.kp;
        c[k + 3] = j.kd;
        c[k + 4] = j.tau_ff;
        c[k + 5] = j.tau_max;
    }
    m_servo->updatePhysiological(s);
}

std::vector<JointCommand> HumanExoSystem::getJointCommands(const State& s) const {
    const Vector& c = m_servo->getCommands(s);
    std::vector<JointCommand> out(kNumActuated);
    for (int i = 0; i < kNumActuated; ++i) {
        const int k = kCommandFields * i;
        out[i] = {c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]};
    }
    return out;
}

void HumanExoSystem::calcJointTorques(const State& s, double* tau) const {
    for (int i = 0; i < kNumActuated; ++i) tau[i] = m_servo->torque(s, i);
}

void HumanExoSystem::calcPassiveJointTorques(const State& s, double* tau) const {
    for (int i = 0; i < kNumActuated; ++i) tau[i] = m_servo->passiveTorque(s, i);
}

std::vector<double> HumanExoSystem::setExoTorques(State& s, const std::vector<double>& tau) const {
    const int n = numExoActuators();
    if (static_cast<int>(tau.size()) != n)
        throw std::invalid_argument(fmt::format("setExoTorques: {} torques for the '{}' exo, expected {}",
                                                tau.size(), toString(m_config.exo.variant), n));
    std::vector<double> applied(n);
    const double limit = m_config.exo.torque_limit;
    for (int a = 0; a < n; ++a) {
        // The hard limit: whatever a controller asks (even NaN), the actuator gives at most this.
        applied[a] = std::isfinite(tau[a]) ? std::clamp(tau[a], -limit, limit) : 0.0;
        const int side = a % 2, axis = a / 2;
        m_discrete.setOneMobilityForce(s, m_exoLinks[side], MobilizerUIndex(axis), applied[a]);
    }
    return applied;
}

std::vector<double> HumanExoSystem::getExoTorques(const State& s) const {
    const int n = numExoActuators();
    std::vector<double> out(n);
    const Vector& f = m_discrete.getAllMobilityForces(s);
    if (f.size() == 0) return out;  // never set: zero
    for (int a = 0; a < n; ++a) out[a] = m_exoLinks[a % 2].getOneFromUPartition(s, a / 2, f);
    return out;
}

void HumanExoSystem::setPelvisForce(State& s, const Vec3& F_G) const {
    m_discrete.setOneBodyForce(s, getPelvis(), SpatialVec(Vec3(0), F_G));
}

void HumanExoSystem::setPelvisWrench(State& s, const SpatialVec& wrench_G) const {
    m_discrete.setOneBodyForce(s, getPelvis(), wrench_G);
}

double HumanExoSystem::getExoJointAngle(const State& s, int a) const {
    if (!hasExo()) {
        const auto& h = m_coords[findCoordinate(kHumanHipAxes[a])];
        return m_matter.getMobilizedBody(h.mobod).getOneQ(s, h.which);
    }
    return m_exoLinks[a % 2].getOneQ(s, a / 2);
}

double HumanExoSystem::getExoJointRate(const State& s, int a) const {
    if (!hasExo()) {
        const auto& h = m_coords[findCoordinate(kHumanHipAxes[a])];
        return m_matter.getMobilizedBody(h.mobod).getOneU(s, h.which);
    }
    return m_exoLinks[a % 2].getOneU(s, a / 2);
}

double HumanExoSystem::calcConstraintViolation(const State& s) const {
    if (m_numConstraintEquations == 0) return 0.0;
    m_system.realize(s, Stage::Position);
    return s.getQErr().size() ? max(abs(s.getQErr())) : 0.0;
}

Vector_<SpatialVec> HumanExoSystem::calcAttachmentForcesOnHuman(const State& s) const {
    Vector_<SpatialVec> out(static_cast<int>(m_bodies.size()), SpatialVec(Vec3(0), Vec3(0)));
    if (!hasExo()) return out;
    m_system.realize(s, Stage::Acceleration);
    for (const Constraint& c : m_exoConstraints) {
        Vector_<SpatialVec> bodyForcesG;
        Vector mobilityForces;
        c.calcConstraintForcesFromMultipliers(s, c.getMultipliersAsVector(s), bodyForcesG, mobilityForces);
        // bodyForcesG is indexed by the constraint's own body numbering.
        for (ConstrainedBodyIndex cb(0); cb < c.getNumConstrainedBodies(); ++cb) {
            const MobilizedBodyIndex mbx = c.getMobilizedBodyFromConstrainedBody(cb).getMobilizedBodyIndex();
            for (std::size_t i = 0; i < m_bodies.size(); ++i)
                if (m_bodies[i].getMobilizedBodyIndex() == mbx) out[static_cast<int>(i)] -= bodyForcesG[cb];
        }
    }
    return out;
}

std::array<Vec3, 2> HumanExoSystem::calcFootGroundForces(const State& s) const {
    std::array<Vec3, 2> F{Vec3(0), Vec3(0)};
    m_system.realize(s, Stage::Velocity);
    Vector_<SpatialVec> bodyForces(m_matter.getNumBodies());
    Vector_<Vec3> particleForces(0);
    Vector mobilityForces(s.getNU());
    for (const auto& sp : m_spheres) {
        if (sp.force.isEmptyHandle()) continue;
        bodyForces.setToZero();
        mobilityForces.setToZero();
        sp.force.calcForceContribution(s, bodyForces, particleForces, mobilityForces);
        F[sp.foot] += bodyForces[sp.body][1];
    }
    return F;
}

Vec3 HumanExoSystem::calcFootCop(const State& s, int foot) const {
    m_system.realize(s, Stage::Velocity);
    Vector_<SpatialVec> bodyForces(m_matter.getNumBodies());
    Vector_<Vec3> particleForces(0);
    Vector mobilityForces(s.getNU());
    Vec3 weighted(0);
    double total = 0;
    for (const auto& sp : m_spheres) {
        if (sp.foot != foot || sp.force.isEmptyHandle()) continue;
        bodyForces.setToZero();
        sp.force.calcForceContribution(s, bodyForces, particleForces, mobilityForces);
        const double fy = bodyForces[sp.body][1][1];
        Vec3 p = m_matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.p_BS);
        p[1] = 0;
        weighted += fy * p;
        total += fy;
    }
    return total > 0 ? weighted / total : Vec3(NaN);
}

std::array<Vec3, 2> HumanExoSystem::calcHeelAndToe(const State& s, int foot) const {
    Vec3 heel(0), toe(0);
    int nh = 0, nt = 0;
    for (const auto& sp : m_spheres) {
        if (sp.foot != foot) continue;
        const Vec3 p = m_matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.p_BS);
        // Rear spheres sit behind the foot's mid-length (the ankle is 5 cm behind it).
        if (sp.p_BS[0] < 0.05) { heel += p; ++nh; } else { toe += p; ++nt; }
    }
    return {nh ? heel / nh : heel, nt ? toe / nt : toe};
}

double HumanExoSystem::calcFootSphereDepth(const State& s, int foot) const {
    m_system.realize(s, Stage::Position);
    const double r = m_config.contact.sphere_radius;
    double lowest = Infinity;
    for (const auto& sp : m_spheres)
        if (sp.foot == foot)
            lowest = std::min(lowest, m_matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.p_BS)[1]);
    return r - lowest;
}

void HumanExoSystem::linearizeDamping(const State& s, VelocityDamping& out) const {
    out.clear();
    m_system.realize(s, Stage::Velocity);
    const ContactConfig& cc = m_config.contact;
    if (cc.enabled) {
        // SmoothSphereHalfSpaceForce's law (Simbody 3.7, SmoothSphereHalfSpaceForce.cpp) with its
        // default smoothing constants cf, bd, bv, which the model does not change; test
        // `the_damping_linearization_matches_the_contact_and_joint_forces` differentiates
        // Simbody's own force numerically against this.
        constexpr double cf = 1e-5, bd = 300, bv = 50;
        const double R = cc.sphere_radius, c = cc.dissipation, vtr = cc.transition_velocity;
        const double us = cc.static_friction, ud = cc.dynamic_friction, uv = cc.viscous_friction;
        const double k = 0.5 * std::pow(cc.stiffness, 2.0 / 3.0);
        const Vec3 up(0, 1, 0);
        for (const auto& sp : m_spheres) {
            const MobilizedBody& mb = m_matter.getMobilizedBody(sp.body);
            const Vec3 p_GS = mb.findStationLocationInGround(s, sp.p_BS);
            const double depth = R - p_GS[1];
            const double fh = (4.0 / 3.0) * k * std::sqrt(R * k) * std::pow(std::sqrt(depth * depth + cf), 1.5) *
                              (0.5 + 0.5 * std::tanh(bd * depth));
            // The force acts at the point midway through the indentation (as Simbody's).
            const Vec3 p_GC = p_GS - (R - 0.5 * depth) * up;
            const Vec3 p_BC = mb.findStationAtGroundPoint(s, p_GC);
            const Vec3 v = mb.findStationVelocityInGround(s, p_BC);
            const double vn = -v[1];  // along the half-space normal, which points down
            const Vec3 vt(v[0], 0, v[2]);
            double fhc, dfhc;
            if (c > 0) {
                const double th = std::tanh(bv * (vn + 2.0 / (3.0 * c)));
                const double S = 0.5 + 0.5 * th;
                fhc = fh * (1 + 1.5 * c * vn) * S;
                dfhc = fh * 1.5 * c * S + fh * (1 + 1.5 * c * vn) * 0.5 * bv * (1 - th * th);
            } else {
                fhc = fh;
                dfhc = 0;
            }
            if (!(fhc > 1e-3)) continue;
            const double slip = std::sqrt(vt.normSqr() + cf), x = slip / vtr;
            const double stribeck = ud + 2 * (us - ud) / (1 + x * x);
            const double ff = fhc * (std::min(x, 1.0) * stribeck + uv * slip);
            const double dstribeck = -4 * (us - ud) * x / ((1 + x * x) * (1 + x * x)) / vtr;
            const double dff = fhc * ((x < 1 ? stribeck / vtr : 0.0) + std::min(x, 1.0) * dstribeck + uv);
            const double g = ff / slip;
            Eigen::Matrix3d P;  // vt vt^T / slip^2
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) P(i, j) = vt[i] * vt[j] / (slip * slip);
            Eigen::Matrix3d tangent = Eigen::Matrix3d::Zero();
            tangent(0, 0) = tangent(2, 2) = 1;
            VelocityDamping::Station st;
            st.body = sp.body;
            st.p_BS = p_BC;
            st.Gamma = g * (tangent - P) + std::max(0.0, dff) * P;
            st.Gamma(1, 1) += std::max(0.0, dfhc);
            out.stations.push_back(st);
        }
    }
    m_servo->linearize(s, out);
}

double HumanExoSystem::calcLowestNonFootHeight(const State& s) const {
    double lowest = Infinity;
    for (const auto& [mbx, p] : m_fallSentinels)
        lowest = std::min(lowest, m_matter.getMobilizedBody(mbx).findStationLocationInGround(s, p)[1]);
    return lowest;
}

Vec3 HumanExoSystem::calcHumanComPosition(const State& s) const {
    Vec3 sum(0);
    for (const auto& b : m_bodies) sum += b.getBodyMass(s) * b.findMassCenterLocationInGround(s);
    return sum / m_humanMass;
}

Vec3 HumanExoSystem::calcHumanComVelocity(const State& s) const {
    Vec3 sum(0);
    for (const auto& b : m_bodies) sum += b.getBodyMass(s) * b.findStationVelocityInGround(s, b.getBodyMassCenterStation(s));
    return sum / m_humanMass;
}

Vec3 HumanExoSystem::calcHumanComAngularVelocity(const State& s) const {
    const Vec3 c = calcHumanComPosition(s), vc = calcHumanComVelocity(s);
    Vec3 L(0);
    Mat33 I(0);
    for (const auto& b : m_bodies) {
        const double m = b.getBodyMass(s);
        const Vec3 r = b.findMassCenterLocationInGround(s) - c;
        const Vec3 v = b.findStationVelocityInGround(s, b.getBodyMassCenterStation(s)) - vc;
        const Rotation& R_GB = b.getBodyRotation(s);
        const Inertia I_B = b.getBodyMassProperties(s).calcCentralInertia();
        const Mat33 I_G = R_GB * I_B.toMat33() * ~R_GB;
        L += I_G * b.getBodyAngularVelocity(s) + m * cross(r, v);
        I += I_G + m * ((~r * r) * Mat33(1) - r * ~r);
    }
    return I.invert() * L;
}

}  // namespace exoguard::model
