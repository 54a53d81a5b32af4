// Cart-pole balance on Simbody: the small continuous-control task of the learning tests.
#pragma once

#include "rl/environment.h"

#include <memory>

namespace exoguard::learning {

/// Parameters of the cart-pole (SI). Defaults follow [Barto, Sutton & Anderson 1983] as in
/// Gym's CartPole-v1, with a continuous force.
struct CartPoleSettings {
  double cartMass_kg = 1.0;
  double poleMass_kg = 0.1;
  double poleHalfLength_m = 0.5;    ///< pivot to centre of mass of the uniform pole
  double maxForce_N = 10.0;         ///< F = maxForce · clip(a, −1, 1)
  double controlInterval_s = 0.02;  ///< force held constant over this interval
  int maxSteps = 500;               ///< time limit → StepEnd::kTruncated
  double xLimit_m = 2.4;            ///< |x| beyond → StepEnd::kTerminated
  double thetaLimit_rad = 0.20944;  ///< |θ| beyond (12°) → StepEnd::kTerminated
  double initialSpread = 0.05;      ///< q, u drawn uniformly in ±this (m, rad, m/s, rad/s)
  double integratorAccuracy = 1e-6; ///< Runge–Kutta–Merson relative accuracy
};

/// A cart on a slider along x of G (Simbody MobilizedBody::Slider) carrying a pole on a pin
/// about z (MobilizedBody::Pin); gravity −9.81 m/s² along y. A horizontal force on the cart
/// (Force::DiscreteForces, a mobility force) is held over each control interval, integrated
/// with Simbody's RungeKuttaMersonIntegrator.
/// Observation (4): [x (m), θ (rad, 0 upright), ẋ (m/s), θ̇ (rad/s)]. Action (1): a.
/// Reward 1 per step, including the one that terminates.
class CartPoleEnv final : public Environment {
 public:
  explicit CartPoleEnv(CartPoleSettings settings = {});
  ~CartPoleEnv() override;
  int getObservationSize() const override { return 4; }
  int getActionSize() const override { return 1; }
  Eigen::VectorXd reset(std::uint64_t seed) override;
  StepResult step(const Eigen::VectorXd& action) override;

 private:
  struct Sim;
  CartPoleSettings m_settings;
  std::unique_ptr<Sim> m_sim;
  int m_steps = 0;
};

}  // namespace exoguard::learning
