#include "tasks/cartpole/cartpole_env.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace exoguard::learning {

struct CartPoleEnv::Sim {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Slider cart;
  SimTK::MobilizedBody::Pin pole;
  SimTK::Force::DiscreteForces discrete{forces, matter};
  SimTK::State defaultState;
  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> integrator;
};

CartPoleEnv::CartPoleEnv(CartPoleSettings s) : m_settings(s), m_sim(std::make_unique<Sim>()) {
  using namespace SimTK;
  if (!(s.cartMass_kg > 0 && s.poleMass_kg > 0 && s.poleHalfLength_m > 0 &&
        s.controlInterval_s > 0 && s.maxSteps >= 1))
    throw std::invalid_argument("CartPoleEnv: masses, length, interval and maxSteps must be > 0");
  Sim& sim = *m_sim;
  Force::Gravity(sim.forces, sim.matter, -YAxis, 9.81);
  const double L = s.poleHalfLength_m, mp = s.poleMass_kg;
  // Cart: a point-like mass (its inertia never matters on a slider).
  Body::Rigid cartBody(MassProperties(s.cartMass_kg, Vec3(0), Inertia(1e-3)));
  // Pole: uniform rod of length 2L from the pivot up +y; inertia about the body origin (pivot).
  const Inertia I_com(mp * 4 * L * L / 12, 1e-6, mp * 4 * L * L / 12);
  Body::Rigid poleBody(MassProperties(mp, Vec3(0, L, 0), I_com.shiftFromMassCenter(Vec3(0, L, 0), mp)));
  sim.cart = MobilizedBody::Slider(sim.matter.Ground(), Transform(), cartBody, Transform());
  sim.pole = MobilizedBody::Pin(sim.cart, Transform(), poleBody, Transform());
  sim.defaultState = sim.system.realizeTopology();
  sim.integrator = std::make_unique<RungeKuttaMersonIntegrator>(sim.system);
  sim.integrator->setAccuracy(s.integratorAccuracy);
}

CartPoleEnv::~CartPoleEnv() = default;

namespace {
Eigen::VectorXd observe(const SimTK::State& state) {
  Eigen::VectorXd o(4);
  o << state.getQ()[0], state.getQ()[1], state.getU()[0], state.getU()[1];
  return o;
}
}  // namespace

Eigen::VectorXd CartPoleEnv::reset(std::uint64_t seed) {
  Sim& sim = *m_sim;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> spread(-m_settings.initialSpread, m_settings.initialSpread);
  SimTK::State state = sim.defaultState;
  for (int i = 0; i < 2; ++i) state.updQ()[i] = spread(rng);
  for (int i = 0; i < 2; ++i) state.updU()[i] = spread(rng);
  state.setTime(0);
  sim.discrete.setOneMobilityForce(state, sim.cart, SimTK::MobilizerUIndex(0), 0.0);
  sim.integrator->initialize(state);
  m_steps = 0;
  return observe(sim.integrator->getState());
}

StepResult CartPoleEnv::step(const Eigen::VectorXd& action) {
  if (action.size() != 1)
    throw std::invalid_argument("CartPoleEnv::step: action has " + std::to_string(action.size()) +
                                " entries, expected 1");
  Sim& sim = *m_sim;
  const double force_N = m_settings.maxForce_N * std::clamp(action(0), -1.0, 1.0);
  SimTK::State& advanced = sim.integrator->updAdvancedState();
  sim.discrete.setOneMobilityForce(advanced, sim.cart, SimTK::MobilizerUIndex(0), force_N);
  sim.integrator->reinitialize(SimTK::Stage::Dynamics, false);
  const double tEnd = double(m_steps + 1) * m_settings.controlInterval_s;
  // After reinitialize() the first stepTo() only reports the start of a continuous interval.
  for (int calls = 0; sim.integrator->getTime() < tEnd; ++calls) {
    if (calls > 1000)
      throw std::runtime_error("CartPoleEnv::step: the integrator did not reach t = " +
                               std::to_string(tEnd) + " s");
    sim.integrator->stepTo(tEnd, tEnd);
  }
  ++m_steps;
  StepResult r;
  r.observation = observe(sim.integrator->getState());
  r.reward = 1.0;
  if (std::abs(r.observation(0)) > m_settings.xLimit_m ||
      std::abs(r.observation(1)) > m_settings.thetaLimit_rad)
    r.end = StepEnd::kTerminated;
  else if (m_steps >= m_settings.maxSteps)
    r.end = StepEnd::kTruncated;
  return r;
}

}  // namespace exoguard::learning
