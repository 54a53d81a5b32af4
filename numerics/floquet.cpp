#include "numerics/floquet.h"

#include <cmath>

#include <Simbody.h>
#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::validation {

OrbitAnalysis analyzePeriodicOrbit(const StrideMap& map, const std::vector<double>& x0, const FixedPointOptions& options) {
  OrbitAnalysis a;
  try {
    a.fixed_point = findFixedPoint(map, x0, options);
  } catch (const StrideFailure& e) {
    a.found = false;
    a.message = std::string("no periodic orbit: a stride could not be completed: ") + e.what();
    return a;
  }
  a.found = a.fixed_point.converged;
  a.message = a.found ? "periodic orbit found: " + a.fixed_point.message
                      : "no periodic orbit: KINSOL did not converge: " + a.fixed_point.message;
  return a;
}

nlohmann::json toJson(const OrbitAnalysis& a) {
  nlohmann::json j;
  j["periodic_orbit_found"] = a.found;
  j["message"] = a.message;
  if (!a.found) {
    j["max_floquet_multiplier"] = nullptr;
    j["multipliers"] = nlohmann::json::array();
    j["orbitally_stable"] = nullptr;
    return j;
  }
  const auto& f = a.fixed_point;
  j["max_floquet_multiplier"] = f.max_multiplier_magnitude;
  j["orbitally_stable"] = f.max_multiplier_magnitude < 1.0;
  j["multipliers"] = nlohmann::json::array();
  for (const auto& m : f.multipliers) j["multipliers"].push_back({{"re", m.real()}, {"im", m.imag()}, {"abs", std::abs(m)}});
  j["fixed_point"] = f.x;
  if (!a.state_names.empty()) j["state_names"] = a.state_names;
  j["residual_inf"] = f.residual_inf;
  j["iterations"] = f.iterations;
  j["evaluations"] = f.evaluations;
  return j;
}

RimlessWheel::RimlessWheel(double l, double alpha, double gamma, double g) : m_l(l), m_alpha(alpha), m_gamma(gamma), m_g(g) {
  if (!(l > 0)) throw InputError(fmt::format("rimless wheel leg length = {} m: expected > 0", l));
  if (!(alpha > 0 && alpha < M_PI / 4)) throw InputError(fmt::format("rimless wheel half angle = {} rad: expected in (0, pi/4)", alpha));
  if (!(gamma > 0 && gamma < alpha)) throw InputError(fmt::format("rimless wheel slope = {} rad: expected in (0, {})", gamma, alpha));
  if (!(g > 0)) throw InputError(fmt::format("rimless wheel gravity = {} m/s^2: expected > 0", g));
}

namespace {
/// Terminates the integration when the stance angle q reaches q_end from above.
class StanceEnd : public SimTK::TriggeredEventHandler {
 public:
  StanceEnd(const SimTK::MobilizedBody& leg, double q_end)
      : SimTK::TriggeredEventHandler(SimTK::Stage::Position), m_leg(leg), m_qEnd(q_end) {
    getTriggerInfo().setTriggerOnRisingSignTransition(false);
    getTriggerInfo().setRequiredLocalizationTimeWindow(1e-11);
  }
  SimTK::Real getValue(const SimTK::State& s) const override { return m_leg.getOneQ(s, 0) - m_qEnd; }
  void handleEvent(SimTK::State&, SimTK::Real, bool& shouldTerminate) const override { shouldTerminate = true; }

 private:
  SimTK::MobilizedBody m_leg;
  double m_qEnd;
};
}  // namespace

double RimlessWheel::stride(double omega) const {
  // Stance angle from the vertical phi (forward +) = -q of a Pin about z with the mass at (0, l, 0).
  const double phiStart = m_gamma - m_alpha, phiEnd = m_gamma + m_alpha;
  if (!std::isfinite(omega) || 0.5 * omega * omega <= (m_g / m_l) * (1 - std::cos(phiStart)))
    throw StrideFailure(fmt::format("rimless wheel: omega = {} rad/s after impact is too slow to pass the vertical", omega));
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, m_g);
  const SimTK::Body::Rigid mass(SimTK::MassProperties(1.0, SimTK::Vec3(0, m_l, 0), SimTK::UnitInertia::pointMassAt(SimTK::Vec3(0, m_l, 0))));
  SimTK::MobilizedBody::Pin leg(matter.Ground(), SimTK::Transform(), mass, SimTK::Transform());
  system.addEventHandler(new StanceEnd(leg, -phiEnd));
  SimTK::State s = system.realizeTopology();
  leg.setOneQ(s, 0, -phiStart);
  leg.setOneU(s, 0, -omega);
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(1e-12);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(s);
  ts.stepTo(10.0);
  if (integ.getTerminationReason() != SimTK::Integrator::EventHandlerRequestedTermination)
    throw StrideFailure("rimless wheel: no heel strike within 10 s");
  const double omegaMinus = -leg.getOneU(integ.getState(), 0);
  return std::cos(2 * m_alpha) * omegaMinus;
}

StrideMap RimlessWheel::getMap() const {
  return [this](const std::vector<double>& x, std::vector<double>& y) { y[0] = stride(x[0]); };
}

double RimlessWheel::getFixedPointClosedForm() const {
  const double c = std::cos(2 * m_alpha);
  return c * std::sqrt(4 * (m_g / m_l) * std::sin(m_alpha) * std::sin(m_gamma) / (1 - c * c));
}

double RimlessWheel::getMultiplierClosedForm() const {
  const double c = std::cos(2 * m_alpha);
  return c * c;
}

}  // namespace exoguard::validation
