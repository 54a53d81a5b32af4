// The environment interface that PPO trains against: reset with a seed, step, sizes.
#pragma once

#include <stdexcept>
#include <string>
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>

namespace exoguard::learning {

/// How a step ended its episode. Termination (a true terminal state: a fall) and truncation
/// (a time limit, or the end of a rollout buffer) are kept apart because GAE treats them
/// differently: after termination the value of the next state is 0, after truncation it is
/// bootstrapped with V(s_{t+1}) [Pardo et al. 2018, "Time limits in reinforcement learning"].
enum class StepEnd : std::uint8_t {
  kContinue = 0,    ///< the episode goes on
  kTerminated = 1,  ///< terminal state reached; V(s_{t+1}) := 0
  kTruncated = 2,   ///< cut by a time limit; V(s_{t+1}) is bootstrapped
};

/// The result of Environment::step().
struct StepResult {
  Eigen::VectorXd observation;  ///< o_{t+1} (getObservationSize()); after an episode end, the
                                ///< final observation of that episode (used for bootstrapping)
  double reward = 0;            ///< r_t, unitless
  StepEnd end = StepEnd::kContinue;
};

/// A continuous-control task. One instance is used by one thread; every MPI rank builds its own
/// through an EnvironmentFactory. Implementations must be deterministic: the same seed given to
/// reset() and the same actions give the same observations and rewards, bit for bit.
class Environment {
 public:
  virtual ~Environment() = default;
  /// Dimension of the observation vector o (fixed for the life of the object).
  virtual int getObservationSize() const = 0;
  /// Dimension of the action vector a. Actions arrive unclipped (a Gaussian sample); the
  /// environment clips or scales them as it documents.
  virtual int getActionSize() const = 0;
  /// Starts a new episode from an initial state drawn with `seed`; returns o_0.
  virtual Eigen::VectorXd reset(std::uint64_t seed) = 0;
  /// Applies `action` (getActionSize()) for one control interval.
  /// @pre reset() was called and the last step did not end the episode.
  virtual StepResult step(const Eigen::VectorXd& action) = 0;

  /// Privileged inputs of the critic ([ppo] asymmetric_critic): what the simulation knows about the
  /// current state and the policy's observation does not (e.g. the undelayed full state behind a
  /// delayed sensor reading). Only the value function sees them, and only in training, so the
  /// policy that is deployed still acts on its observation alone [Pinto et al. 2018, "Asymmetric
  /// actor critic for image-based robot learning", RSS]. 0 (the default): the task has none.
  virtual int getCriticObservationSize() const { return 0; }
  /// The critic's inputs (getCriticObservationSize()) for the state of the observation that the
  /// last reset() or step() returned (for an episode end, the final state, used for bootstrapping).
  /// Called at most once per reset() and step(). The default has none.
  virtual Eigen::VectorXd getCriticObservation() const { return {}; }

  /// What the env keeps from one episode to the next that its later episodes depend on (e.g. a
  /// bank of stored starts), as bytes the trainer stores in each checkpoint, so that a resumed run
  /// continues as the unbroken one would. Called at every checkpoint, after the iteration's
  /// collection. The default (an env whose episodes depend on their seed alone) keeps nothing.
  virtual std::string getResumeState() const { return {}; }
  /// Rebuilds what getResumeState() described, on resume, before the first reset(). @throws
  /// std::runtime_error for bytes this env did not write. The default accepts only empty bytes.
  virtual void setResumeState(const std::string& state) {
    if (!state.empty())
      throw std::runtime_error("this environment keeps no state across episodes, but the checkpoint has " +
                               std::to_string(state.size()) + " bytes of it (another task's checkpoint?)");
  }
};

/// Builds the environment of one worker. `rank` is the MPI rank (0 without mpirun); factories
/// may use it, but determinism comes from the seeds given to reset().
using EnvironmentFactory = std::function<std::unique_ptr<Environment>(int rank)>;

}  // namespace exoguard::learning
