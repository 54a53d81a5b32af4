// The human walking task (Kumar et al. 2020, Sec. III-A; DeepMimic [Peng 2018]): imitate the
// retargeted walking clip under random pushes. Shared by the training environment and the
// controller that runs a trained policy, so both see exactly the same observation and action.
#pragma once

#include <algorithm>
#include <array>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "controllers/human_controller.h"
#include "controllers/pd_gains.h"
#include "rl/environment.h"
#include "tasks/walk/walk_curriculum.h"
#include "rl/exported_policy.h"
#include "model/delay_line.h"
#include "model/push.h"
#include "model/reference_motion.h"
#include "model/simulation.h"

namespace exoguard {
class StrictTable;
}

namespace exoguard::learning {

struct WalkSchedule;   // tasks/walk/walk_schedule.h
struct ScheduleClock;

/// Everything that defines the walking task. TOML section [env]; units in names.
struct WalkTaskConfig {
    int policy_interval_steps = 16;   ///< control steps (2 ms) per action: 32 ms, ~31 Hz as DeepMimic's 30 Hz
    double episode_seconds = 10.0;    ///< time limit (truncation) [s]
    double observation_delay = 0.040; ///< the human's sensing latency [s] (the paper's 40 ms)
    double action_limit = 1.0;        ///< |PD target offset| clip [rad]
    /// [s], [0, 0.2]: the servo targets are the reference's pose this long ahead of the reward's,
    /// so that a person whose joints answer a reflex delay and an activation late (the young and
    /// older profiles, about 45 ms) is sent the pose when it must be on its way. 0: the paper's.
    double target_lead = 0.0;
    /// The walker's own step timing (the walker issue's foot placement): with it the action has a
    /// 24th entry, the speed of the reference's clock, rate = clamp(1 + a[23], phase_rate_min,
    /// phase_rate_max), held over the policy interval; the reference's phase advances at that
    /// rate, so a step can come sooner or later than the clip's. Without it (the paper's) the
    /// clock runs at 1.
    bool phase_rate_action = false;
    double phase_rate_min = 0.7, phase_rate_max = 1.4;  ///< [-], 0 < min <= 1 <= max <= 3
    /// The reference gait's step length and cadence relative to the clip's (ReferenceMotion::
    /// withGaitScale), each in [0.5, 1.5]: a person who walks with shorter steps than the clip (the
    /// older profile's walker) imitates the clip so scaled. 1, 1: the clip itself.
    double reference_stride_scale = 1.0, reference_cadence_scale = 1.0;
    // Reward r = w_q exp(-k_q sum (q-q^)^2) + w_c exp(-k_c |c-c^|^2) + w_e exp(-k_e sum |e-e^|^2)
    //          - w_tau sum (tau / torque_scale)^2      (the paper's 5, 2, 0.5, 0.005)
    double w_q = 5.0, w_c = 2.0, w_e = 0.5, w_tau = 0.005;
    // Landing penalty (not the paper's): - w_grf e², e = max(0, F/W - grf_threshold), F the largest
    // total vertical ground force of the policy interval's control steps and W the weight of the
    // person and the device. A foot slammed down at 1-2 m/s gives a 30 ms spike of 3-4 body
    // weights that Winter's first peak (1.1) does not have (docs/history.md, 2026-12-25). 0: off.
    double w_grf = 0.0;
    double grf_threshold = 1.2;       ///< [body weights], [0.5, 5]
    // Clock penalty (not the paper's): - w_rate (rate - 1)², rate the reference clock's speed chosen
    // for the interval (phase_rate_action). Free to choose, walker v4 ran its clock at 1.3x the clip's
    // unpushed, and its left and right steps 12 % apart; the penalty keeps the clip's own timing
    // unless a push makes a sooner step worth it. 0: off.
    double w_rate = 0.0;
    double k_q = 2.0;                 ///< [1/rad^2], DeepMimic's pose scale
    double k_c = 10.0;                ///< [1/m^2]
    double k_e = 40.0;                ///< [1/m^2], DeepMimic's end-effector scale
    double torque_scale = 100.0;      ///< [N m]: torques enter the penalty in units of 100 N m
    /// The whole reward is multiplied by this (1/7.5: at most 1 a step, as DeepMimic's). A positive
    /// scale changes no optimum and, with normalised advantages, no policy step: it keeps returns
    /// in the value network's comfortable range.
    double reward_scale = 1.0 / 7.5;
    // Pushes (the paper's training distribution): uniform magnitude and direction, 50 ms.
    double push_max = 800.0;          ///< [N]
    double push_direction_max = 90.0; ///< [deg], directions uniform in [-max, max]
    double push_duration = 0.050;     ///< [s]
    double first_push_min = 1.0, first_push_max = 3.0;  ///< first push time after the start [s]
    double push_interval_min = 2.0, push_interval_max = 4.0;  ///< between pushes [s]
    double max_com_deviation = 1.0;   ///< horizontal COM distance from the reference ending the episode [m]
    std::string exo = "none";         ///< the walking policy learns without a device
    /// The person ([env] human_profile, model/human_profile.h): young for every new run. A trained
    /// walker's config without the key predates the profiles and was trained on `paper`
    /// (loadWalkerPolicy reads it so).
    model::HumanProfile human_profile = model::HumanProfile::Young;
    /// Factors on the default PD gains (controllers::defaultPdGains) of named coordinates, kp and kd
    /// alike so that each joint's damping ratio stays: TOML `pd_gain_scale = { hip_flexion_l = 0.5 }`,
    /// each in [0.01, 10]. A name that is not an actuated coordinate is an error when the task is built.
    std::vector<std::pair<std::string, double>> pd_gain_scale;
    /// What moves the reference's phase. kClock: time alone (DeepMimic's). kTouchdown: time, and
    /// at each landing of a foot the phase is reset to that foot's landing phase in the clip, so a
    /// step taken early or late starts the reference's next step with it (phase resetting at
    /// heel strike). The reset is skipped when it would move the phase by more than
    /// phase_sync_max_jump of a cycle.
    enum class PhaseSync { kClock, kTouchdown };
    PhaseSync phase_sync = PhaseSync::kClock;
    double phase_sync_max_jump = 0.15;  ///< [cycles], (0, 0.5]
    double phase_sync_min_clear = 0.2;  ///< [s] a foot is clear of the ground before a contact counts as a landing
    /// [s], [0, 1]: 0 jumps the phase at a landing; > 0 moves it there at a steady rate over this
    /// time, so that the reference pose, the PD targets and the reward's targets stay continuous.
    double phase_sync_blend = 0.0;
    /// The simulation the walker runs on: [env] integrator (model::toString of a fixed-step
    /// IntegratorKind) and [env] substep [s], a divisor of the 2 ms control interval. The
    /// default is the model's; every shipped policy was trained and scored on it.
    model::IntegratorKind integrator = model::IntegratorConfig{}.kind;
    double substep = model::IntegratorConfig{}.substep;
};

/// The model configuration a walker of this task runs on: its person ([env] human_profile), exo
/// ([env] exo) and integrator.
/// Callers that dress the person differently (a device's actuation) change exo afterwards.
model::ModelConfig makeWalkerModelConfig(const WalkTaskConfig& task);

/// The reference a walker of @p task imitates: the retargeted clip, scaled by the task's
/// reference_stride_scale and reference_cadence_scale. Every walker scene loads it through this.
model::ReferenceMotion loadWalkReference(const model::HumanExoSystem& system, const WalkTaskConfig& task);

/// Reads [env] strictly (unknown keys are errors naming them).
void readWalkTaskConfig(StrictTable& table, WalkTaskConfig& config);
/// Reads [env] from a config file; a file without it gives the defaults.
WalkTaskConfig loadWalkTaskConfig(const std::string& path);
/// Reads a trained walker's [env] (loadWalkTaskConfig), where a missing human_profile means the
/// walker was trained before the profiles existed, on `paper`.
WalkTaskConfig loadTrainedWalkTaskConfig(const std::string& path);

constexpr int kWalkObservationSize = 53;
/// The servo target offsets, one per actuated coordinate: the whole action of the paper's walker.
constexpr int kWalkActionSize = 23;
/// The action's size under `config`: 23, or 24 with [env] phase_rate_action.
inline int walkActionSize(const WalkTaskConfig& config) { return kWalkActionSize + (config.phase_rate_action ? 1 : 0); }

/// Left/right mirror images through the sagittal plane (x forward, y up, z right; coordinate
/// order and anatomical signs of docs/notation.md). Joint values swap sides unchanged (left and
/// right axes are already mirrored), lumbar bending and rotation change sign; the COM velocity
/// (a vector) flips z, the COM angular velocity (a pseudo-vector) flips x and y; the phase moves
/// half a cycle (the retargeted clip is its own mirror half a cycle later). Each is its own inverse.
Eigen::VectorXd mirrorWalkObservation(const Eigen::VectorXd& observation);
Eigen::VectorXd mirrorWalkAction(const Eigen::VectorXd& action);

/// The reward's parts for one state: each kernel's value in [0, 1] and the torque sum.
struct WalkRewardTerms {
    double pose = 0;          ///< exp(−k_q Σ (q − q̂)²)
    double com = 0;           ///< exp(−k_c |c − ĉ|²)
    double end_effector = 0;  ///< exp(−k_e Σ |e − ê|²)
    double torque_sq = 0;     ///< Σ (τ / torque_scale)²
    /// max(0, F/W − grf_threshold) of the interval (w_grf > 0; else 0): the landing penalty's e.
    double grf_excess = 0;
    /// rate − 1 of the interval's reference clock (phase_rate_action; else 0): the clock penalty's d.
    double phase_rate_offset = 0;
    double total = 0;         ///< reward_scale (w_q pose + w_c com + w_e end_effector − w_tau torque_sq − w_grf grf_excess² − w_rate phase_rate_offset²)
    double com_deviation = 0; ///< horizontal |c − ĉ| [m], what ends an episode (WalkTask::comDeviation)
    /// q − q̂ per actuated coordinate (the model's order) [rad]: which joints the pose term pays for.
    std::array<double, kWalkActionSize> pose_error{};
};

/// The task's sensing and actuation around a running simulation.
class WalkTask {
public:
    WalkTask(const model::HumanExoSystem& system, const model::ReferenceMotion& reference, WalkTaskConfig config);
    /// Resets the latency line to the current state and sets the clip time offset (the start phase).
    void reset(const SimTK::State& state, double clip_time_offset);
    /// Records the state at the end of a control step into the latency line (and, with w_grf > 0,
    /// the interval's largest vertical ground force).
    void record(const SimTK::State& state);
    /// A policy interval begins: the landing penalty's largest force starts again from 0.
    void beginInterval() { m_peakVerticalGrf = 0; }
    /// 53-D: the 52 physical values of `observation_delay` ago, then the current phase.
    Eigen::VectorXd observe(const SimTK::State& state) const;
    /// PD commands for the current control step: reference pose plus the (clipped) offsets.
    void commands(const SimTK::State& state, const Eigen::VectorXd& action, std::vector<model::JointCommand>& out) const;
    /// Reward of the state (after a policy step).
    double reward(const SimTK::State& state) const { return calcRewardTerms(state).total; }
    /// The reward and its parts.
    WalkRewardTerms calcRewardTerms(const SimTK::State& state) const;
    /// Horizontal distance of the COM from the reference COM [m].
    double comDeviation(const SimTK::State& state) const;
    /// The reference pose at a clip time as a State (exo assembled, Stage::Velocity), for its
    /// kinematics. Kept until a different clip time is asked for: the reward, the COM deviation
    /// and the recovery task's reward and critic all ask for the same one in a control step.
    const SimTK::State& referenceStateAt(double clip_time) const;
    /// The phase rate of an action (phase_rate_action), held until the next: 1 without one.
    void setPhaseRate(const Eigen::VectorXd& action);
    double getPhaseRate() const { return m_rate; }
    double clipTime(const SimTK::State& state) const {
        const double t = state.getTime();
        return m_shift == 0 ? t + m_offset : t + m_offset + m_shift * std::min(1.0, (t - m_shiftStart) / m_shiftDuration);
    }
    /// Takes the phase of `other` (a task on the same reference): its clip time offset and any
    /// phase reset still being blended in.
    void followPhaseOf(const WalkTask& other) {
        m_offset = other.m_offset;
        m_rate = other.m_rate;
        m_lastRecord = other.m_lastRecord;
        m_shift = other.m_shift;
        m_shiftStart = other.m_shiftStart;
        m_shiftDuration = other.m_shiftDuration;
    }
    const WalkTaskConfig& getConfig() const { return m_config; }
    /// Phase resets made and skipped (too large) since the last reset (PhaseSync::kTouchdown).
    int getPhaseResets() const { return m_phaseResets; }
    int getPhaseResetsSkipped() const { return m_phaseResetsSkipped; }

private:
    const model::HumanExoSystem& m_system;
    const model::ReferenceMotion& m_reference;
    WalkTaskConfig m_config;
    controllers::PdGains m_gains;
    model::DelayLine<std::array<double, 52>> m_delay;
    double m_offset = 0;
    // phase_rate_action: the clock's rate since m_lastRecord [s of state time]; record() folds the
    // clip time it gained or lost into m_offset, so clipTime stays t + m_offset (+ a blend).
    double m_rate = 1, m_lastRecord = 0;
    // A phase reset being blended in (phase_sync_blend > 0): m_shift [s of clip time] is added in
    // full at m_shiftStart + phase_sync_blend [s], and is folded into m_offset at the next record().
    double m_shift = 0, m_shiftStart = 0, m_shiftDuration = 1;
    // PhaseSync::kTouchdown: since when each foot has been clear of the ground [s]; -1 in contact.
    std::array<double, 2> m_clearSince{-1, -1};
    int m_phaseResets = 0, m_phaseResetsSkipped = 0;
    double m_peakVerticalGrf = 0;  // [body weights] since beginInterval(), recorded when w_grf > 0
    double m_weight = 0;           // [N] of the person and the device
    void syncPhaseToTouchdowns(const SimTK::State& state);
    mutable SimTK::State m_scratch;  // FK of the reference pose
    // The clip time m_scratch holds. A copied task poses afresh: whether a copied State keeps its
    // realized kinematics is not something to lean on.
    struct UnsetOnCopy {
        double t = SimTK::NaN;
        UnsetOnCopy() = default;
        UnsetOnCopy(const UnsetOnCopy&) {}
        UnsetOnCopy& operator=(const UnsetOnCopy&) {
            t = SimTK::NaN;
            return *this;
        }
    };
    mutable UnsetOnCopy m_scratchClipTime;
    struct Targets {
        SimTK::Vec3 com;
        std::array<SimTK::Vec3, 4> ee;  // feet and hands, from the COM
    };
    Targets targetsOf(const SimTK::State& s) const;
};

/// The training environment: one HumanExoSystem, random start phases and random pushes.
class WalkEnv : public Environment {
public:
    explicit WalkEnv(const WalkTaskConfig& config);
    /// With a training curriculum: `level` is read at every reset (push scale) and step (assist),
    /// and is updated between iterations by the trainer's hook.
    WalkEnv(const WalkTaskConfig& config, WalkCurriculumConfig curriculum,
            std::shared_ptr<const WalkCurriculumLevel> level);
    int getObservationSize() const override { return kWalkObservationSize; }
    int getActionSize() const override { return walkActionSize(m_config); }
    Eigen::VectorXd reset(std::uint64_t seed) override;
    StepResult step(const Eigen::VectorXd& action) override;
    const model::HumanExoSystem& getSystem() const { return *m_system; }
    const model::ReferenceMotion& getReference() const { return *m_reference; }
    /// Replaces the pushes reset() drew for this episode (times from its start, the episode's
    /// clock): a study's chosen pushes instead of the training distribution's.
    void setPushes(std::vector<model::Push> pushes);
    /// The reward terms of the last step() (zeros after reset or a diverged step).
    const WalkRewardTerms& getLastRewardTerms() const { return m_lastTerms; }
    /// Training stages (tasks/walk/walk_schedule.h): at every reset the task is rebuilt on the
    /// config the schedule gives at `clock`'s iteration, when that differs from the current one.
    void setSchedule(std::shared_ptr<const WalkSchedule> schedule, std::shared_ptr<const ScheduleClock> clock);
    /// The task configuration the current episode runs on.
    const WalkTaskConfig& getConfig() const { return m_config; }

private:
    void schedulePushes();
    WalkTaskConfig m_baseConfig;
    std::shared_ptr<const WalkSchedule> m_schedule;
    std::shared_ptr<const ScheduleClock> m_clock;
    WalkRewardTerms m_lastTerms;
    WalkTaskConfig m_config;
    std::unique_ptr<model::HumanExoSystem> m_system;
    std::unique_ptr<model::ReferenceMotion> m_reference;
    std::unique_ptr<WalkTask> m_task;
    std::unique_ptr<model::Simulation> m_sim;
    SimTK::State m_initial;
    std::mt19937_64 m_rng;
    double m_startTime = 0;
    WalkCurriculumConfig m_curriculum;
    std::shared_ptr<const WalkCurriculumLevel> m_level;
};

/// The walking task at a fixed curriculum level (`evaluate task`, the Python Walk env): `task` with
/// the assistant's gains of `curriculumFile`'s [curriculum] (empty: none) at `assist` (0..1) and
/// [env]'s pushes scaled by `pushScale` (0..1). The names say how the caller spells the two
/// values in messages (e.g. "--assist", "--push-scale").
/// @throws InputError for a value out of range, or an assistant without [curriculum] gains.
std::unique_ptr<WalkEnv> makeWalkEnvAtLevel(const WalkTaskConfig& task, const std::string& curriculumFile, double assist,
                                            double pushScale, const std::string& assistName,
                                            const std::string& pushScaleName);

/// A trained walking policy driving the person: the HumanController of `simulate --policy`.
class WalkPolicyController : public controllers::HumanController {
public:
    WalkPolicyController(const model::HumanExoSystem& system, const model::ReferenceMotion& reference,
                         const ExportedPolicy& policy, WalkTaskConfig config, double clip_time_offset = 0);
    /// A copy of `other` mid-run (same latency line and action) that runs `policy`: branches
    /// running in parallel each need their own policy object (inference uses work buffers).
    WalkPolicyController(const WalkPolicyController& other, const ExportedPolicy& policy)
        : m_task(other.m_task), m_policy(policy), m_offset(other.m_offset), m_step(other.m_step),
          m_action(other.m_action) {}
    void reset(const model::HumanExoSystem& system, const SimTK::State& state) override;
    void compute(const model::HumanExoSystem& system, const SimTK::State& state,
                 std::vector<model::JointCommand>& commands) override;
    const WalkTask& getTask() const { return m_task; }

private:
    WalkTask m_task;
    const ExportedPolicy& m_policy;
    double m_offset;
    long long m_step = 0;
    Eigen::VectorXd m_action;
};

}  // namespace exoguard::learning
