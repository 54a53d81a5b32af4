#pragma once
/// @file tuning.h
/// `exoguard tune` (issue 10): fit model parameters to reference data by bounded minimisation.
///
/// A tune config (TOML, strict: unknown keys are errors) names
///   - the parameters, by path, each with bounds and a start value:
///       model.<path>                               any numeric ModelConfig field (model_config.h,
///                                                  setModelParameter: "contact.stiffness", ...)
///       human.body.<body>.mass_kg                  a body's mass in the human description
///       human.body.<body>.com_m.<x|y|z>            a body's centre of mass in its frame
///       human.coordinate.<name>.damping_Nms_per_rad   a joint coordinate's viscous damping
///       human.coordinate.<name>.stiffness_Nm_per_rad  its passive spring about 0
///   - the trial each evaluation produces ("clip_inverse_dynamics": the retargeted clip on the
///     candidate model with its joint moments by inverse dynamics; smooth in the parameters, so
///     Ipopt with finite-difference gradients fits it. "clip_tracking": the PD tracking controller
///     simulating the candidate model for `duration` s; piecewise smooth at best (contact events,
///     falls), so CMA-ES is the solver for it);
///   - the objective: a weighted sum of mean squared errors between the trial's mean gait-cycle
///     curves (gait_events.h, getCycleSignalNames) and Winter (1991), and of squared errors of gait
///     metrics against targets;
///   - the solver: "ipopt" (gradient-based; gradients by finite differences of the objective) or
///     "cmaes" (derivative-free, seeded).
/// See configs/ for shipped configs and identification/README.md ("exoguard tune").

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "model/model_config.h"
#include "model/model_description.h"
#include "numerics/bounded_optimizer.h"
#include "validation/gait_events.h"
#include "validation/gait_trial.h"
#include "validation/report.h"
#include "validation/winter_reference.h"

namespace exoguard::validation {

/// One tuned parameter.
struct TuneParameter {
  std::string path;   ///< as above
  double lower = 0;   ///< bound, finite
  double upper = 0;   ///< bound, finite, >= lower
  double start = 0;   ///< start value inside the bounds
};

/// One curve term: weight · mean over the 101 points of (trial − Winter)², in the model's signs
/// and units (rad for angles, N·m/kg for moments, N/kg for GRF). `remove_offset` compares shapes
/// (both curves de-meaned first), as for Winter's 2-D hip angle.
struct TuneCurveTerm {
  std::string signal;          ///< one of getCycleSignalNames()
  Side side = Side::Right;     ///< the leg (its strides start at its own heel strike, as Winter's)
  double weight = 1;           ///< >= 0
  bool remove_offset = false;
};

/// One metric term: weight · (value − target)².
struct TuneMetricTerm {
  std::string name;            ///< getTuneMetricNames()
  double target = 0;
  double weight = 1;           ///< >= 0
};

/// The names accepted in [[objective.metric]]: "stride_duration" (s, mean over both legs),
/// "stance_percent" (% of the stride, mean over both legs), "walking_speed" (m/s, mean pelvis
/// forward speed over the trial).
const std::vector<std::string>& getTuneMetricNames();

/// The model an evaluation builds its trial from.
struct TuneModel {
  model::HumanDescription human;
  model::ModelConfig config;
};

struct TuneConfig {
  std::string file;                           ///< where it was read from (messages)
  std::string trial = "clip_inverse_dynamics";
  double duration = 5.0;                      ///< s, clip_tracking only, (0, 60]
  std::string human_file;                     ///< empty: the shipped kima port
  std::vector<TuneParameter> parameters;
  std::vector<TuneCurveTerm> curves;
  std::vector<TuneMetricTerm> metrics;
  /// Added to the objective when an evaluation's trial has no complete stride on a leg a term
  /// needs (a fall), so a derivative-free search can rank such candidates (default 100).
  double failure_penalty = 100;
  OptimizerKind solver = OptimizerKind::Ipopt;
  OptimizerOptions options;                   ///< tolerance, max_iterations, seed, population
};

/// Reads a tune config. @throws InputError naming the file, the field, the value and what was
/// expected — an unknown parameter path included (checked against @p human and a default
/// ModelConfig, so the message names the parameter's field).
TuneConfig readTuneConfig(const std::filesystem::path& path, const model::HumanDescription& human);

/// Sets one parameter of @p model by its path. @throws InputError for an unknown path or a value
/// out of the field's range (@p where names the config field in the message).
void setTuneParameter(TuneModel& model, const std::string& path, double value, const std::string& where);

/// One evaluation of the objective.
struct TuneEvaluation {
  double objective = 0;
  std::vector<double> term_values;  ///< curves then metrics, each already weighted
  std::vector<std::string> term_names;
  int failed_terms = 0;             ///< terms that took failure_penalty
  GaitCycleAnalysis cycles;         ///< of the trial
};

/// Builds the trial of one candidate model (the CLI supplies it: clip + inverse dynamics, or a
/// simulation). May throw InputError.
using TrialBuilder = std::function<GaitTrial(const TuneModel& model)>;

/// The objective of @p config on @p trial.
TuneEvaluation evaluateTuneObjective(const TuneConfig& config, const GaitTrial& trial, const WinterReference& winter);

struct TuneResult {
  std::vector<double> start, best;  ///< parameter values, config order
  TuneEvaluation before, after;
  OptimizationResult optimization;
  double wall_seconds = 0;
};

/// Runs the tuning: base model (human file + default ModelConfig), the start values set, the
/// solver on the objective, progress on @p out. @throws InputError for a bad config or model.
TuneResult runTuning(const TuneConfig& config, const TuneModel& base, const TrialBuilder& build,
                     const WinterReference& winter, std::ostream& out);

/// Writes DIR/tuned_parameters.toml (path = value, with before/after objective in comments),
/// DIR/tune_result.json, DIR/human_tuned.toml when human.* parameters were tuned, DIR/model_tuned.toml
/// (the tuned model for --model-config: its model.* parameters and human file), and the report
/// (DIR/index.html, figures/) with one section: before/after curves against Winter, objective
/// before/after per term. @return the exit code of the report run (0 / 2).
int writeTuneOutputs(const TuneConfig& config, const TuneModel& base, const TuneResult& result,
                     const WinterReference& winter, const std::filesystem::path& dir, bool make_figures,
                     std::ostream& out, std::ostream& err);

}  // namespace exoguard::validation
