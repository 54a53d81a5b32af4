#include "model/physiological_actuation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace exoguard::model {

double saturateTorque(double x, double low, double high, double* slope) {
    const double bound = x >= 0 ? high : low;
    const double knee = kSaturationKnee * bound, span = (1 - kSaturationKnee) * bound;
    const double ax = std::abs(x);
    if (ax <= knee) {
        if (slope) *slope = 1;
        return x;
    }
    const double decay = std::exp(-(ax - knee) / span);
    if (slope) *slope = decay;
    return std::copysign(knee + span * (1 - decay), x);
}

double firstOrderActivation(double a, double e, double tau, double dt) {
    return e + (a - e) * std::exp(-dt / tau);
}

PhysiologicalActuation::PhysiologicalActuation(NeuromuscularProfile profile, double control_interval)
    : m_profile(std::move(profile)), m_n(static_cast<int>(m_profile.joints.size())) {
    if (!(control_interval > 0)) throw std::invalid_argument("PhysiologicalActuation: control interval must be > 0");
    m_delaySteps = static_cast<int>(std::lround(m_profile.reflex_delay / control_interval));
    m_slots = m_delaySteps + 1;
}

SimTK::Vector PhysiologicalActuation::makeInitialState() const {
    return SimTK::Vector(kHeader + kPerJoint * m_n + m_slots * m_n * kRecord, 0.0);
}

std::pair<double, double> PhysiologicalActuation::bounds(int i, double q, double u) const {
    const JointStrength& js = m_profile.joints[i];
    return {strengthBound(js.positive, q, u), strengthBound(js.negative, q, -u)};
}

void PhysiologicalActuation::update(double t, const double* q, const double* u, const double* c,
                                    SimTK::Vector& st) const {
    const bool started = st[0] != 0;
    int head = static_cast<int>(st[2]);
    auto writeRecord = [&](int slot) {
        for (int i = 0; i < m_n; ++i) {
            const int r = recordBase(slot, i), k = kFields * i;
            st[r] = q[i];
            st[r + 1] = u[i];
            st[r + 2] = c[k];
            st[r + 3] = c[k + 1];
            st[r + 4] = c[k + 2];
            st[r + 5] = c[k + 3];
            st[r + 6] = c[k + 4];
        }
    };
    if (!started) {
        for (int slot = 0; slot < m_slots; ++slot) writeRecord(slot);
        head = 0;
    } else {
        head = (head + 1) % m_slots;
        writeRecord(head);
    }
    // The record a reflex delay ago: m_delaySteps updates back, the oldest of the ring.
    const int delayed = (head + 1) % m_slots;
    const double dt = started ? t - st[1] : 0.0;
    for (int i = 0; i < m_n; ++i) {
        const int b = jointBase(i), r = recordBase(delayed, i);
        const double qd = st[r], ud = st[r + 1];
        const double ak = m_profile.intrinsic_stiffness_fraction, ad = m_profile.intrinsic_damping_fraction;
        const double fb = (1 - ak) * st[r + 4] * (st[r + 2] - qd) + (1 - ad) * st[r + 5] * (st[r + 3] - ud) + st[r + 6];
        const auto [Tp, Tn] = bounds(i, qd, ud);
        const double ep = std::clamp(fb / Tp, 0.0, 1.0), en = std::clamp(-fb / Tn, 0.0, 1.0);
        double ap, an;
        if (started) {
            ap = firstOrderActivation(st[b], st[b + 2], st[b + 4], dt);
            an = firstOrderActivation(st[b + 1], st[b + 3], st[b + 5], dt);
        } else {  // start in equilibrium with the first command
            ap = ep;
            an = en;
        }
        st[b] = ap;
        st[b + 1] = an;
        st[b + 2] = ep;
        st[b + 3] = en;
        st[b + 4] = ep > ap ? m_profile.activation_time : m_profile.deactivation_time;
        st[b + 5] = en > an ? m_profile.activation_time : m_profile.deactivation_time;
        st[b + 6] = st[r + 2];
        st[b + 7] = st[r + 3];
        st[b + 8] = st[r + 4];
        st[b + 9] = st[r + 5];
    }
    st[0] = 1;
    st[1] = t;
    st[2] = head;
}

PhysiologicalActuation::Decay PhysiologicalActuation::decayAt(const SimTK::Vector& st, double t) const {
    if (st[0] == 0) return {};
    const double dt = t - st[1];
    return {std::exp(-dt / m_profile.activation_time), std::exp(-dt / m_profile.deactivation_time)};
}

std::pair<double, double> PhysiologicalActuation::activations(const SimTK::Vector& st, int i, double t) const {
    return activations(st, i, decayAt(st, t));
}

std::pair<double, double> PhysiologicalActuation::activations(const SimTK::Vector& st, int i, const Decay& d) const {
    if (st[0] == 0) return {0.0, 0.0};
    const int b = jointBase(i);
    // The time constant of each direction was chosen at the update (rising or falling).
    const double kp = st[b + 4] == m_profile.activation_time ? d.on : d.off;
    const double kn = st[b + 5] == m_profile.activation_time ? d.on : d.off;
    return {st[b + 2] + (st[b] - st[b + 2]) * kp, st[b + 3] + (st[b + 1] - st[b + 3]) * kn};
}

double PhysiologicalActuation::torque(const SimTK::Vector& st, int i, const Decay& decay, double q, double u,
                                      double* dtau_du) const {
    if (st[0] == 0) {  // never commanded: limp
        if (dtau_du) *dtau_du = 0;
        return 0.0;
    }
    const int b = jointBase(i);
    const auto [ap, an] = activations(st, i, decay);
    const double ak = m_profile.intrinsic_stiffness_fraction, ad = m_profile.intrinsic_damping_fraction;
    auto at = [&, ap = ap, an = an](double uu) {
        const auto [Tp, Tn] = bounds(i, q, uu);
        const double intrinsic = ak * st[b + 8] * (st[b + 6] - q) + ad * st[b + 9] * (st[b + 7] - uu);
        return saturateTorque(intrinsic + ap * Tp - an * Tn, Tn, Tp);
    };
    if (dtau_du) {
        // Everything the torque does with u: the intrinsic damping, the force-velocity curves
        // (strength falls with concentric speed: they damp) and, saturated, the bound's own slope.
        // Taken implicitly they keep a strongly activated light segment (a swinging foot,
        // I ~ 0.01 kg m^2) stable at 2 ms steps. Central differences: exact to O(h^2) for this
        // C1 law, and one place that cannot drift from the law itself.
        constexpr double h = 1e-6;
        *dtau_du = (at(u + h) - at(u - h)) / (2 * h);
    }
    return at(u);
}

}  // namespace exoguard::model
