#pragma once
/// @file gait_statistics.h
/// Spatio-temporal gait statistics of one walking trial (what `exoguard simulate --json` reports as
/// "gait"): speed, cadence, step length and time per side and their symmetry.
///
/// Lengths are measured along the direction of progression, not along a fixed axis of G: a walker
/// that turns (the learned walking policies drift by tens of degrees over a minute) would otherwise
/// get step lengths shortened by the cosine of its heading, and negative ones once it faces back.
/// The direction of each step is that of the COM's horizontal displacement (x and z of G, y up)
/// over the step, i.e. between the two heel strikes that bound it; averaging over a step removes the
/// COM's side-to-side sway.

#include "validation/gait_events.h"
#include "validation/gait_trial.h"

namespace exoguard::validation {

/// NaN where a value cannot be computed (too few events). Units in names.
struct GaitStatistics {
  double speed_mps = 0;              ///< COM path length between the first and last heel strike over that time
                                     ///< (horizontal; net displacement over the trial when < 2 strikes)
  int steps = 0;                     ///< steps counted (a heel strike after one of the other foot)
  double cadence_steps_per_min = 0;  ///< heel strikes per minute between the first and the last
  /// Mean over the steps ending in a left heel strike: the left heel there ahead of the right heel at
  /// the right's preceding strike (footprint to footprint, as a pressure walkway measures it, so that
  /// the trailing heel's rise does not shorten it), along the step's direction [m].
  double step_length_left_m = 0;
  double step_length_right_m = 0;
  double step_time_left_s = 0;       ///< mean, from the right heel strike to the left one
  double step_time_right_s = 0;
  double step_length_symmetry = 0;   ///< left / right
  double step_time_symmetry = 0;     ///< left / right
  /// Change of the direction of progression from the first step to the last [deg], + to the left
  /// (a turn towards −z of G, docs/notation.md).
  double heading_change_deg = 0;
};

/// @throws InputError from detectFootEvents on bad options.
GaitStatistics calcGaitStatistics(const GaitTrial& trial, const GaitEventOptions& options = {});

}  // namespace exoguard::validation
