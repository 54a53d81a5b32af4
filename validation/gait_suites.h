#pragma once
/// @file gait_suites.h
/// The gait suites of `exoguard validate`, run on one GaitTrial against the shipped references:
///   gait_cycle      events, strides, cadence; writes curves/gait_cycle.csv
///   joint_angles    hip, knee, ankle angles against Winter (1991) mean +- SD
///   hip_loop        hip moment against hip angle: ranges, net work, direction, against Winter
///   joint_moments   hip, knee, ankle moments against Winter; inverse-dynamics residual at the pelvis
///   foot_placement  next foot position after a push against the Wang-type model and Hof's XcoM rule

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <vector>

#include "validation/foot_placement.h"
#include "validation/gait_events.h"
#include "validation/gait_trial.h"
#include "validation/report.h"
#include "validation/winter_reference.h"

namespace exoguard::validation {

/// The references the gait suites compare against.
struct ReferenceSet {
  WinterReference winter;
  FootPlacementModel foot_placement;
  std::string foot_placement_citation;
};

/// Reads winter1991_normal_cadence.csv (+ .meta.json) and foot_placement_moore2015.json from @p dir.
/// @throws InputError naming the file.
ReferenceSet loadReferenceSet(const std::filesystem::path& dir = getDefaultReferenceDataDir());

struct GaitSuiteOptions {
  GaitEventOptions events;
  FootPlacementOptions foot_placement;  ///< its `events` are replaced by `events` above
  double push_threshold = 1.0;          ///< N; |F_GPush| above this is a push
};

/// The five gait suites on @p trial (checked here: @throws InputError for a bad trial).
std::vector<std::shared_ptr<const Suite>> makeGaitSuites(std::shared_ptr<const GaitTrial> trial,
                                                         std::shared_ptr<const ReferenceSet> references,
                                                         const GaitSuiteOptions& options = {});

/// Convenience for the CLI: checks @p trial, loads the references from the default folder, runs the
/// gait suites (plus @p extra_suites) and writes the report. @return 0 / 1 / 2 as runValidation.
int validateGaitTrial(const GaitTrial& trial, const ValidateOptions& options, std::ostream& out, std::ostream& err,
                      const std::vector<std::shared_ptr<const Suite>>& extra_suites = {});

/// `exoguard validate --motion FILE`: readGaitTrialCsv then validateGaitTrial. Bad file: 2.
int validateMotionFile(const std::filesystem::path& motion_csv, const ValidateOptions& options, std::ostream& out,
                       std::ostream& err);

/// The 101 rows of curves/gait_cycle.csv for one leg, in Winter's sign conventions (flexion and
/// dorsiflexion +, extensor and plantarflexor moments +), mean over strides, heel strike at 0 %.
/// Columns: pct, hip_flexion_deg, knee_flexion_deg, ankle_dorsiflexion_deg, hip_moment_Nm_per_kg,
/// knee_moment_Nm_per_kg, ankle_moment_Nm_per_kg, each followed by its `_sd` column. NaN where the
/// trial has no such signal or the leg no stride.
OutputTable makeGaitCycleTable(const LegCycles& leg);

}  // namespace exoguard::validation
