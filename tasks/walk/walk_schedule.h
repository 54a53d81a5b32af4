// Training stages as schedules over PPO iterations ([schedule] of a walking config), so that one
// command trains a walker from scratch: e.g. servo gains that start at the default (where a
// zero-action policy can begin to walk) and fall to a person's, or a pose kernel that sharpens.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tasks/walk/walk_task.h"

namespace exoguard {
class StrictTable;
}

namespace exoguard::learning {

/// A value over iterations: piecewise-linear between its points, constant before the first and
/// after the last. TOML: `[[iteration, value], ...]`, iterations strictly increasing.
struct ScheduledValue {
    std::vector<std::pair<long long, double>> points;
    double at(long long iteration) const;
};

struct WalkSchedule {
    ScheduledValue k_q;          ///< [env] k_q; empty: not scheduled
    ScheduledValue target_lead;  ///< [env] target_lead [s]; empty: not scheduled
    ScheduledValue w_grf;        ///< [env] w_grf, the landing penalty's weight; empty: not scheduled
    ScheduledValue w_tau;        ///< [env] w_tau, the torque penalty's weight; empty: not scheduled
    ScheduledValue w_rate;       ///< [env] w_rate, the clock penalty's weight; empty: not scheduled
    /// [env] phase_rate_max, the fastest reference clock the walker may choose; empty: not scheduled
    ScheduledValue phase_rate_max;
    /// [schedule.pd_gain_scale]: per coordinate, the factor on its default gains (replacing [env]
    /// pd_gain_scale's for that coordinate).
    std::vector<std::pair<std::string, ScheduledValue>> pd_gain_scale;
    /// Every series of the schedule, the per-coordinate gains included (for loops over stages).
    std::vector<const ScheduledValue*> allSeries() const;
    bool empty() const;
    /// The last point's iteration over all series: from there on every value is constant.
    long long endIteration() const;
    /// `base` with the scheduled values of `iteration`.
    WalkTaskConfig apply(const WalkTaskConfig& base, long long iteration) const;
};

/// Reads [schedule] strictly: unknown keys, a coordinate that is not actuated, iterations out of
/// order or values out of their [env] ranges are InputErrors naming file, line and key.
WalkSchedule readWalkSchedule(StrictTable& table);
/// The [schedule] of a config file (empty without one).
WalkSchedule loadWalkSchedule(const std::string& path);

/// The iteration the envs of one process read their schedule at, set by the trainer's hook.
struct ScheduleClock {
    long long iteration = 0;
};

}  // namespace exoguard::learning
