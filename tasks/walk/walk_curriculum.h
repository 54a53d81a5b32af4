// The walking policy's training curriculum: a fading "virtual assistant" on the pelvis, then pushes
// that grow to the full training distribution, both advanced by how long episodes last.
#pragma once

#include <SimTKcommon.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "rl/training_log.h"
#include "config/strict_toml.h"

namespace exoguard::model {
class HumanExoSystem;
struct ReferencePose;
}  // namespace exoguard::model

namespace exoguard::learning {

/// [curriculum] of a walking config. The assistant is the curriculum of Yu, Turk & Liu (2018,
/// "Learning symmetric and low-energy locomotion", ACM TOG 37(4)): a PD wrench on the pelvis toward
/// the reference pelvis pose (horizontal position and orientation, never height, so the legs still
/// carry the weight), scaled by a level that falls from 1 to 0 as the policy copes. After it has
/// gone, the push magnitudes grow from 0 to the full [env] push_max. The reward, state and action
/// are untouched; only training episodes see the assistant.
struct WalkCurriculumConfig {
    bool enabled = false;
    double assist_position_kp = 2000.0;   ///< [N/m], horizontal pelvis position
    double assist_position_kd = 200.0;    ///< [N s/m]
    double assist_rotation_kp = 400.0;    ///< [N m/rad], pelvis orientation
    double assist_rotation_kd = 40.0;     ///< [N m s/rad]
    double initial_assist = 1.0;          ///< assistant level at the start of the curriculum
    double initial_push_scale = 0.0;      ///< push_max multiplier at the start of the curriculum
    /// An iteration whose mean episode lasts at least this fraction of [env] episode_seconds
    /// advances the curriculum by one step: the assist falls by assist_step, or once it is 0 the
    /// push scale rises by push_step. Shorter episodes hold it where it is.
    double advance_episode_fraction = 0.6;
    /// An iteration whose mean episode lasts less than this fraction of episode_seconds moves the
    /// curriculum one step back: the push scale falls by push_step, or with no pushes yet the assist
    /// rises by assist_step (up to 1). 0 (the default) never retreats; else below
    /// advance_episode_fraction. Like the terrain levels of legged_gym (Rudin et al. 2022), it keeps
    /// the task where the policy copes instead of letting the assistant go faster than it learns.
    double retreat_episode_fraction = 0.0;
    /// An advance also needs the iteration's mean reward per step (mean return / mean episode
    /// length of its finished episodes, in the task's units: at most 1) to reach this. 0 (the
    /// default) does not look at it. The assistant is then withdrawn only while the policy still
    /// imitates: without it, imitation learned under the assistant was traded for balance as the
    /// assistant went (learning/README.md).
    double advance_min_reward_per_step = 0.0;
    double assist_step = 0.02;
    double push_step = 0.02;
};

void readWalkCurriculumConfig(StrictTable& table, WalkCurriculumConfig& config);
/// Reads [curriculum] from a config file; absent means disabled.
WalkCurriculumConfig loadWalkCurriculumConfig(const std::string& path);

/// Where a curriculum stands. Without a curriculum: no assistant, full pushes.
struct WalkCurriculumLevel {
    double assist = 0.0;      ///< [0, 1] multiplier of the assistant's gains
    double push_scale = 1.0;  ///< [0, 1] multiplier of push_max
};

/// The advance rule, a pure function of the level and one iteration's log row.
WalkCurriculumLevel advanceCurriculum(const WalkCurriculumConfig& config, WalkCurriculumLevel level,
                                      const IterationLog& row, double episode_seconds, double control_seconds_per_step);

/// The curriculum's history, one CSV row per iteration (iteration, assist, push_scale), so that a
/// resumed run picks up the level of its checkpoint's iteration.
class CurriculumHistory {
public:
    explicit CurriculumHistory(std::filesystem::path path) : m_path(std::move(path)) {}
    /// The level recorded for `iteration` (or the last one before it); `fallback` if none.
    WalkCurriculumLevel levelAt(std::int64_t iteration, WalkCurriculumLevel fallback) const;
    /// Appends a row (creating the file with a header), dropping rows at or after `iteration`.
    void append(std::int64_t iteration, const WalkCurriculumLevel& level) const;

private:
    std::filesystem::path m_path;
};

/// The assistant's wrench (torque, force at the pelvis origin) in G for `state`, toward `reference`,
/// at `level` (0 gives zero).
SimTK::SpatialVec calcAssistWrench(const WalkCurriculumConfig& config, double level,
                                   const model::HumanExoSystem& system, const SimTK::State& state,
                                   const model::ReferencePose& reference);

}  // namespace exoguard::learning
