// The joint actuation of a physiological person (profiles young and older): each servo command
// passes through a reflex delay, first-order activation dynamics and the joint's strength bound
// (model/README.md, "Human profiles", gives the equations and their sources).
//
// Per actuated coordinate i, with the command (q*, u*, kp, kd, tau_ff) the controller sets once per
// control interval and the joint's angle q and speed u:
//   feedback  tau_fb = (1 - ak) kp (q*_d - q_d) + (1 - ad) kd (u*_d - u_d) + tau_ff_d, everything a
//             reflex delay d old (the command too: it reaches the joint through the same loop);
//   excitation e+ = clamp(tau_fb / T+(q_d, u_d), 0, 1), e- = clamp(-tau_fb / T-(q_d, -u_d), 0, 1),
//             held over the interval;
//   activation da/dt = (e - a) / tau, tau = tau_on while a rises, tau_off while it falls, one for
//             each direction's muscles (so a reversal deactivates one group while the other rises);
//             solved in closed form within the interval;
//   torque    tau = S(ak kp (q*_d - q) + ad kd (u*_d - u) + a+ T+(q, u) - a- T-(q, -u)), where the
//             first two terms are the intrinsic stiffness and damping, acting at once on the current
//             state about the set-point the delayed command gives (ak, ad: the profile's intrinsic
//             stiffness and damping fractions), and S a C1 saturation into [-T-, T+].
// The state of all this (activations, excitations, the proprioceptive and command history) is a
// discrete variable of the Simbody State: snapshots branch with it.
#pragma once

#include <vector>

#include <Simbody.h>

#include "model/human_profile.h"

namespace exoguard::model {

/// S's knee: below this share of the bound the saturation is the identity.
constexpr double kSaturationKnee = 0.9;
/// C1 saturation of x into [-low, high] (low, high > 0): identity inside the knee, then an
/// exponential approach to the bound; never reaches it. `slope` (if given) gets dS/dx.
double saturateTorque(double x, double low, double high, double* slope = nullptr);

/// The first-order response at time dt after a (with excitation e held): e + (a - e) exp(-dt/tau).
double firstOrderActivation(double a, double e, double tau, double dt);

class PhysiologicalActuation {
public:
    /// The command layout of HumanExoSystem: kFields numbers per coordinate.
    static constexpr int kFields = 6;  // q_target, u_target, kp, kd, tau_ff, tau_max (unused here)

    /// @param control_interval [s] the commands' period; the reflex delay is rounded to whole intervals.
    PhysiologicalActuation(NeuromuscularProfile profile, double control_interval);

    const NeuromuscularProfile& getProfile() const { return m_profile; }
    int numCoordinates() const { return m_n; }
    /// The reflex delay in control intervals (the delay the model applies is this times the interval).
    int getDelaySteps() const { return m_delaySteps; }

    /// The discrete variable's initial value: not yet started (the first update fills the history
    /// with the state it sees and starts each activation at its excitation).
    SimTK::Vector makeInitialState() const;
    /// Marks `state` not started (a new pose: the history it holds is of another motion).
    static void restart(SimTK::Vector& state) { state[0] = 0; }

    /// At a control instant t: records the joints' (q, u) and the commands, then sets the
    /// excitations from the record of a reflex delay ago. Call once per control interval.
    void update(double t, const double* q, const double* u, const double* commands, SimTK::Vector& state) const;

    /// exp(-dt/tau) of the two time constants at time t: what every coordinate's activation
    /// decays by since the last update (computed once per force evaluation).
    struct Decay {
        double on = 1, off = 1;
    };
    Decay decayAt(const SimTK::Vector& state, double t) const;
    /// The activations of coordinate i at time t (positive and negative direction).
    std::pair<double, double> activations(const SimTK::Vector& state, int i, double t) const;
    std::pair<double, double> activations(const SimTK::Vector& state, int i, const Decay& decay) const;
    /// The joint torque of coordinate i at angle q, speed u [N m], its activations decayed by
    /// `decay` (decayAt the evaluation time); `dtau_du` (if given) gets the torque's derivative
    /// in u through its intrinsic damping and the strength's force-velocity curves (for implicit
    /// integration).
    double torque(const SimTK::Vector& state, int i, const Decay& decay, double q, double u,
                  double* dtau_du = nullptr) const;
    double torque(const SimTK::Vector& state, int i, double t, double q, double u, double* dtau_du = nullptr) const {
        return torque(state, i, decayAt(state, t), q, u, dtau_du);
    }
    /// The bounds T+(q, u) and T-(q, -u) of coordinate i [N m].
    std::pair<double, double> bounds(int i, double q, double u) const;

private:
    // Layout of the state vector.
    static constexpr int kHeader = 3;       // started flag, time of the last update, ring head
    static constexpr int kPerJoint = 10;    // a+, a-, e+, e-, tau+, tau-, q*_d, u*_d, kp_d, kd_d
    static constexpr int kRecord = 7;       // q, u, q*, u*, kp, kd, tau_ff
    int jointBase(int i) const { return kHeader + kPerJoint * i; }
    int recordBase(int slot, int i) const { return kHeader + kPerJoint * m_n + (slot * m_n + i) * kRecord; }

    NeuromuscularProfile m_profile;
    int m_n = 0;
    int m_delaySteps = 0;
    int m_slots = 1;
};

}  // namespace exoguard::model
