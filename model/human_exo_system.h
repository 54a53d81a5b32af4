// The Simbody system of a person (the 29-DoF kima port) wearing a hip exoskeleton, with
// foot-ground contact, joint limits, damping, gravity, joint servos, exo actuators and pushes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/model_config.h"
#include "model/model_description.h"
#include "model/velocity_damping.h"

namespace exoguard::model {

class PhysiologicalActuation;

/// Per-coordinate servo command, held over a control interval and evaluated at every integrator
/// stage. The paper profile: tau = clamp(kp (q_target - q) + kd (u_target - u) + tau_ff, +-tau_max).
/// The young and older profiles: the same command through a reflex delay, activation dynamics and
/// the joint's strength bound (model/physiological_actuation.h); tau_max is not used.
struct JointCommand {
    double q_target = 0;   ///< [rad]
    double u_target = 0;   ///< [rad/s]
    double kp = 0;         ///< [N m/rad]
    double kd = 0;         ///< [N m s/rad]
    double tau_ff = 0;     ///< [N m]
    double tau_max = 1e4;  ///< [N m]
};

/// Where an actuated coordinate lives in Simbody.
struct CoordinateHandle {
    std::string name;
    SimTK::MobilizedBodyIndex mobod;
    int which = 0;         ///< the mobilizer's q (= u) index
    double range_low = 0, range_high = 0;
};

/// The human (and exo) as one Simbody MultibodySystem.
///
/// Threads: build one HumanExoSystem per thread that simulates. Two threads stepping their own
/// States on one shared system give different trajectories run to run (measured: a 1 s pushed
/// stand under PD, RMS q difference up to 3e-2 against the serial run, with or without contact,
/// pushes and joint stops). A plausible cause, not confirmed: Simbody's GeneralForceSubsystem
/// keeps its force-evaluation task objects in the subsystem, not in the State, so concurrent
/// realizations share them. Const queries of one state from one thread are fine.
class HumanExoSystem : public VelocityDampingSource {
public:
    HumanExoSystem(HumanDescription human, ModelConfig config);
    ~HumanExoSystem() override;
    HumanExoSystem(const HumanExoSystem&) = delete;
    HumanExoSystem& operator=(const HumanExoSystem&) = delete;

    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    SimTK::MultibodySystem& updSystem() { return m_system; }
    const SimTK::SimbodyMatterSubsystem& getMatter() const { return m_matter; }
    const HumanDescription& getHuman() const { return m_human; }
    const ModelConfig& getConfig() const { return m_config; }

    // ---- Structure ------------------------------------------------------------------------
    static constexpr int kNumActuated = 23;
    /// The 23 actuated coordinates, in the order of docs/notation.md.
    const std::vector<CoordinateHandle>& getCoordinates() const { return m_coords; }
    int findCoordinate(const std::string& name) const;  ///< index or -1
    const SimTK::MobilizedBody& getBody(const std::string& name) const;  ///< human body by name
    const SimTK::MobilizedBody& getPelvis() const { return m_bodies.front(); }
    int numBodies() const { return static_cast<int>(m_bodies.size()); }
    const SimTK::MobilizedBody& getBody(int i) const { return m_bodies[i]; }
    double getHumanMass() const { return m_humanMass; }
    double getExoMass() const { return m_exoMass; }
    /// Total DoF of the human (6 + 23) and of the whole system including exo links.
    int numHumanDofs() const { return 6 + kNumActuated; }
    int numConstraintEquations() const { return m_numConstraintEquations; }

    // ---- State ----------------------------------------------------------------------------
    /// The default state: standing, feet flat on the ground (about 2 mm penetration), all joints
    /// at zero but the ankles, which lean the straight body forward until the COM is above the
    /// middle of the contact spheres; the exo assembled, all commands zero. Stage::Velocity.
    SimTK::State makeDefaultState() const;
    /// Sets pelvis pose and velocity, then the 23 coordinates and speeds (rad, rad/s), and
    /// moves the exo links so that the constraints hold (position and velocity).
    void setHumanState(SimTK::State& s, const SimTK::Transform& X_GP, const SimTK::SpatialVec& V_GP,
                       const double* q23, const double* u23) const;
    /// Moves exo links and frame onto the human (projection); call after changing human q or u.
    void assembleExo(SimTK::State& s) const;
    void getCoordinateValues(const SimTK::State& s, double* q23) const;
    void getCoordinateSpeeds(const SimTK::State& s, double* u23) const;
    /// The person's profile, and its actuation for young and older (null for paper).
    HumanProfile getHumanProfile() const { return m_config.human.profile; }
    const PhysiologicalActuation* getPhysiologicalActuation() const;
    /// Forgets the physiological person's reflex history and activations in `s`: the next
    /// setJointCommands starts them afresh from the state it sees (setHumanState does this, as a
    /// new pose has another past). No-op for paper.
    void restartPhysiology(SimTK::State& s) const;
    /// Standing height at the zero pose [m]: top of the highest body's inertia box to the bottom
    /// of the lowest contact sphere (kima: 1.70 m). The strength scale's height unless
    /// [model.human] height is given.
    double getStature() const;
    /// Height that puts the lowest contact sphere exactly on the ground at the current pose.
    double calcStandingPelvisHeight(const SimTK::State& s) const;

    // ---- Actuation (discrete variables in the State: held until changed) ------------------
    /// Sets the servo commands at a control instant. For a physiological profile this is also the
    /// instant its reflex history records the state and its excitations change: call it once per
    /// control interval (the control step does).
    void setJointCommands(SimTK::State& s, const std::vector<JointCommand>& commands) const;
    std::vector<JointCommand> getJointCommands(const SimTK::State& s) const;
    /// Servo torques the commands produce in state s (Stage::Velocity) [N m], 23 values.
    void calcJointTorques(const SimTK::State& s, double* tau23) const;
    /// The joints' own passive torques in state s (Stage::Velocity) [N m], 23 values: damping, limit
    /// stops and springs. Servo + passive is the net joint moment inverse dynamics would find.
    void calcPassiveJointTorques(const SimTK::State& s, double* tau23) const;
    /// Exo actuator torques [N m], clamped here to +-torque_limit whatever is asked; returns the
    /// applied values. Order: flexion_l, flexion_r[, adduction_l, adduction_r].
    std::vector<double> setExoTorques(SimTK::State& s, const std::vector<double>& tau) const;
    std::vector<double> getExoTorques(const SimTK::State& s) const;
    int numExoActuators() const { return exoActuatorCount(m_config.exo.variant); }
    /// A force on the pelvis COM, in G [N], held until changed.
    void setPelvisForce(SimTK::State& s, const SimTK::Vec3& F_G) const;
    /// A wrench on the pelvis, (torque, force at the pelvis origin) in G [N m, N], held until changed.
    void setPelvisWrench(SimTK::State& s, const SimTK::SpatialVec& wrench_G) const;

    // ---- Exo ------------------------------------------------------------------------------
    bool hasExo() const { return m_config.exo.variant != ExoVariant::None; }
    /// The exo pelvis frame body (invalid handle without an exo).
    const SimTK::MobilizedBody& getExoFrame() const { return m_exoFrame; }
    /// Exo hip encoder angle and rate of one actuator axis (index as setExoTorques).
    double getExoJointAngle(const SimTK::State& s, int axis) const;
    double getExoJointRate(const SimTK::State& s, int axis) const;
    /// Largest position-constraint error [m or rad] (Stage::Position).
    double calcConstraintViolation(const SimTK::State& s) const;
    /// Constraint forces of the attachments on the human bodies, in G, at their origins
    /// (realizes Stage::Acceleration): one SpatialVec per human body.
    SimTK::Vector_<SimTK::SpatialVec> calcAttachmentForcesOnHuman(const SimTK::State& s) const;

    // ---- Contact --------------------------------------------------------------------------
    /// Ground reaction force on each foot, in G [N] (Stage::Velocity); index 0 left, 1 right.
    std::array<SimTK::Vec3, 2> calcFootGroundForces(const SimTK::State& s) const;
    /// Centre of pressure of one foot on the ground (G), valid when its normal force > 0.
    SimTK::Vec3 calcFootCop(const SimTK::State& s, int foot) const;
    /// Heel and toe points of a foot in G (Stage::Position): the mean of its rear, and of its
    /// front, contact-sphere centres.
    std::array<SimTK::Vec3, 2> calcHeelAndToe(const SimTK::State& s, int foot) const;
    /// How deep the foot's deepest contact sphere is in the ground [m] (Stage::Position): the
    /// sphere radius less its centre's height; > 0 in contact, < 0 clear of the ground.
    double calcFootSphereDepth(const SimTK::State& s, int foot) const;
    /// The contact spheres' friction and dissipation, and the joints' damping, servo rate gains
    /// and limit-stop dissipation, linearized in u about `s` (Stage::Velocity): the stiff
    /// velocity terms ImplicitDampingEuler takes implicitly. Left out (explicit): spheres carrying
    /// under 1 mN, the friction's negative slopes (Stribeck) and its coupling to the normal speed,
    /// so every block is positive semi-definite.
    void linearizeDamping(const SimTK::State& s, VelocityDamping& out) const override;
    /// Lowest point of any non-foot body above the ground [m] (for fall detection).
    double calcLowestNonFootHeight(const SimTK::State& s) const;
    const SimTK::MobilizedBody& getFoot(int side) const { return side == 0 ? m_footL : m_footR; }

    // ---- Whole-body quantities (Stage::Velocity) ------------------------------------------
    SimTK::Vec3 calcHumanComPosition(const SimTK::State& s) const;
    SimTK::Vec3 calcHumanComVelocity(const SimTK::State& s) const;
    /// Average angular velocity of the human about its COM: w = I_c^-1 L_c (Orin's centroidal
    /// angular velocity) [rad/s], in G.
    SimTK::Vec3 calcHumanComAngularVelocity(const SimTK::State& s) const;

private:
    void solveExoLinkSpeeds(SimTK::State& s) const;  // exo link speeds that follow the thighs
    class JointForcesImpl;
    struct ContactSphere {
        SimTK::Force force;  // empty when contact is disabled
        int foot;  // 0 left, 1 right
        SimTK::MobilizedBodyIndex body;
        SimTK::Vec3 p_BS;
    };
    void buildHuman();
    void buildExo();
    double calcStatureAtZeroPose() const;

    HumanDescription m_human;
    ModelConfig m_config;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;
    std::vector<SimTK::MobilizedBody> m_bodies;       // human bodies in description order
    std::vector<CoordinateHandle> m_coords;
    SimTK::MobilizedBody m_footL, m_footR;
    std::vector<ContactSphere> m_spheres;
    std::vector<std::pair<SimTK::MobilizedBodyIndex, SimTK::Vec3>> m_fallSentinels;
    SimTK::Force::DiscreteForces m_discrete;
    SimTK::Force::Custom m_servoForce;                // the joints' passive forces and servos
    JointForcesImpl* m_servo = nullptr;               // owned by m_servoForce
    struct JointPassive {                             // per actuated coordinate; 0: the term is off
        double damping = 0;                           // c [N m s/rad]
        double stiffness = 0;                         // k [N m/rad] about q = 0
        double stop_k = 0, stop_d = 0;                // limit stiffness [N m/rad], dissipation [s/rad]
        double low = 0, high = 0;                     // limit bounds [rad]
    };
    std::vector<JointPassive> m_passive;
    // Exo
    SimTK::MobilizedBody m_exoFrame;
    std::array<SimTK::MobilizedBody, 2> m_exoLinks;
    std::vector<SimTK::Constraint> m_exoConstraints;
    std::array<SimTK::MobilizedBody, 2> m_thighs;
    double m_humanMass = 0, m_exoMass = 0, m_stature = 0;
    std::unique_ptr<PhysiologicalActuation> m_physiological;  // young and older; null for paper
    int m_numConstraintEquations = 0;
    mutable SimTK::State m_defaultState;
};

}  // namespace exoguard::model
