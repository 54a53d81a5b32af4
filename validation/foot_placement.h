#pragma once
/// @file foot_placement.h
/// Foot-placement references: a linear model of the Wang & Srinivasan (2014) form and Hof's
/// extrapolated-centre-of-mass rule, their fitting on any GaitTrial, and their use after a push.
///
/// A step runs from the heel strike of the stance foot S to the heel strike (landing) of the other
/// foot O. Mid-stance is the instant `mid_stance_fraction` of the way through single support
/// (O's toe-off to O's landing). All positions are relative to the stance foot's placement point
/// (its heel, or the foot point a source provides), horizontal components only: x fore-aft (+ forward),
/// z lateral (+ right), in G.
///
/// Wang-type model [Wang & Srinivasan 2014, Biol Lett 10:20140405, form only]: with the state
///   s = (p_x, p_z, v_x, v_z) of the body point (COM or pelvis) relative to the stance foot at mid-stance,
///   Δu_k = K_k · Δs,  k ∈ {fore-aft, lateral},
/// where u is the landing position of O relative to S and Δ are deviations from the means over steps
/// of the same stance leg (fitted per stance leg on de-meaned data, least squares).
///
/// Hof's rule [Hof 2008, Hum Mov Sci 27:112–125; Hof, Gazendam & Sinke 2005, J Biomech 38:1–8]:
///   u = XcoM + b,  XcoM = p + v / ω0,  ω0 = sqrt(g / l),
/// evaluated at O's landing, with p, v the COM relative to the stance foot, l the pendulum length and
/// b a constant offset per stance leg (fore-aft and lateral), the mean of u − XcoM over steps.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "validation/gait_events.h"
#include "validation/gait_trial.h"

namespace exoguard::validation {

constexpr double kGravity = 9.81;  ///< m/s^2

enum class BodyPoint { Com, Pelvis };
const char* getBodyPointName(BodyPoint b);  ///< "com" / "pelvis"

struct FootPlacementOptions {
  BodyPoint body_point = BodyPoint::Com;  ///< whose state predicts the step
  double mid_stance_fraction = 0.5;       ///< (0, 1) of single support; default 0.5
  double leg_length = 0;                  ///< l for XcoM (m); 0 = mean height of the body point (default)
  GaitEventOptions events;
};

/// One step, its predictors and its outcome (horizontal, relative to the stance foot, m and m/s).
struct Step {
  Side stance = Side::Left;
  double t_stance_heel_strike = 0;  ///< s
  double t_swing_toe_off = 0;       ///< s
  double t_mid_stance = 0;          ///< s
  double t_landing = 0;             ///< s
  Eigen::Vector4d state_mid = Eigen::Vector4d::Zero();  ///< (p_x, p_z, v_x, v_z) at mid-stance (m, m/s)
  Eigen::Vector2d xcom_landing = Eigen::Vector2d::Zero();  ///< XcoM (x, z) at landing, needs ω0 (m)
  Eigen::Vector4d state_landing = Eigen::Vector4d::Zero();  ///< (p_x, p_z, v_x, v_z) at landing
  Eigen::Vector2d foot = Eigen::Vector2d::Zero();  ///< landing position of the swing foot (x, z) (m)
};

/// Steps of a checked trial. Needs the stance-foot point (p_GHeel) of both feet and the body point's
/// position and velocity. The stance foot's position and velocity are taken at mid-stance (foot flat)
/// and carried to the landing at that velocity (a treadmill belt moves it; overground it stands), so
/// both the state and the landing position are relative to where the stance foot stands on its belt
/// or floor. Steps without a heel strike of the stance foot and a toe-off of the swing foot before the
/// landing are skipped. xcom_landing uses options.leg_length.
/// @throws InputError naming the missing field.
std::vector<Step> extractSteps(const GaitTrial& trial, const FootPlacementOptions& options = {});

/// Least-squares fit y ≈ mean_y + gains · (x − mean_x) on N samples.
struct LinearFit {
  Eigen::VectorXd gains;       ///< (p)
  Eigen::VectorXd mean_input;  ///< (p)
  double mean_output = 0;
  double r_squared = 0;        ///< 1 − SS_res / SS_tot
  double residual_sd = 0;      ///< sqrt(SS_res / (N − p − 1)), unit of y
  int n = 0;
  double predict(const Eigen::VectorXd& x) const { return mean_output + gains.dot(x - mean_input); }
};

/// @param x (N x p) inputs, @param y (N) outputs. @throws InputError if N <= p + 1 or the inputs are
/// rank-deficient after de-meaning.
LinearFit fitLinear(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

/// Hof's offset per stance leg: b = mean(u − XcoM) and its SD, per axis.
struct HofFit {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< b (x, z) (m)
  Eigen::Vector2d sd = Eigen::Vector2d::Zero();      ///< SD of u − XcoM (x, z) (m)
  int n = 0;
};

/// Both references for one stance leg.
struct StanceFit {
  LinearFit fore_aft;  ///< output u_x, inputs state_mid
  LinearFit lateral;   ///< output u_z, inputs state_mid
  HofFit hof;
};

/// The fitted references, per stance leg (indexed by toIndex(Side)).
struct FootPlacementModel {
  BodyPoint body_point = BodyPoint::Com;
  double mid_stance_fraction = 0.5;
  double leg_length = 1.0;  ///< l (m) used for ω0 = sqrt(g / l)
  std::array<StanceFit, 2> stance;
  nlohmann::json metadata = nlohmann::json::object();  ///< citation, source file, licence, notes
  double getOmega0() const;  ///< rad/s
  const StanceFit& getStance(Side s) const { return stance[toIndex(s)]; }
};

/// Mean height (y in G) of the body point over the trial (m): the default pendulum length l.
/// @throws InputError if the trial lacks that point.
double calcMeanBodyPointHeight(const GaitTrial& trial, BodyPoint body_point);

/// Fits both references on @p steps, whose xcom_landing must use @p leg_length (extractSteps with the
/// same options.leg_length, or setXcomForLegLength). @throws InputError if a stance leg has N <= 5 steps.
FootPlacementModel fitFootPlacement(const std::vector<Step>& steps, double leg_length,
                                    const FootPlacementOptions& options = {});

/// extractSteps + fitFootPlacement on one trial (what exoguard_fit_foot_placement does), with
/// options.leg_length = 0 meaning the trial's mean body-point height. Metadata is left empty.
FootPlacementModel fitFootPlacementOnTrial(const GaitTrial& trial, const FootPlacementOptions& options = {});

/// Recomputes Step::xcom_landing for ω0 = sqrt(g / leg_length).
void setXcomForLegLength(std::vector<Step>& steps, double leg_length);

/// JSON form of the model (the shipped reference_data/foot_placement_moore2015.json).
void writeFootPlacementModelJson(const FootPlacementModel& model, const std::filesystem::path& path);
/// @throws InputError naming the file and the missing or wrong key.
FootPlacementModel readFootPlacementModelJson(const std::filesystem::path& path);

/// A push found in F_GPush: an interval where |F| exceeds the threshold.
struct PushEvent {
  double t_start = 0, t_end = 0;                  ///< s
  Eigen::Vector3d peak_F_G = Eigen::Vector3d::Zero();  ///< force at the largest |F| (N, G)
  double impulse = 0;                              ///< ∫|F| dt (N·s)
};
std::vector<PushEvent> detectPushes(const GaitTrial& trial, double threshold_N = 1.0);

/// What each reference predicts for one step, and the error against what happened.
struct FootPlacementPrediction {
  Step step;
  Eigen::Vector2d nominal_foot = Eigen::Vector2d::Zero();  ///< mean unperturbed landing (m)
  Eigen::Vector2d predicted_wang = Eigen::Vector2d::Zero();
  Eigen::Vector2d predicted_hof = Eigen::Vector2d::Zero();
  double error_wang = 0;  ///< |predicted − actual|, horizontal (m)
  double error_hof = 0;
  bool nominal_from_reference = false;  ///< no unperturbed steps of this stance leg: the model's means used
};

/// Predicts each step in @p targets from its own state, as a deviation from @p nominal_steps of the same
/// stance leg (the unperturbed steps of the same trial): Wang: u = ū + K (s − s̄); Hof: u = ū + (XcoM − X̄coM),
/// i.e. the offset b is the trial's own. Where a stance leg has no nominal step the model's fitted means
/// (and Hof's fitted b) are used and `nominal_from_reference` is set. The steps' xcom_landing is taken as
/// given (computed with the trial's own leg length).
std::vector<FootPlacementPrediction> predictFootPlacement(const FootPlacementModel& model,
                                                          const std::vector<Step>& nominal_steps,
                                                          const std::vector<Step>& targets);

/// One gain of a motion's own foot-placement strategy beside the reference model's.
struct StrategyGain {
  Side stance = Side::Left;
  std::string name;         ///< fore_aft_gain_vx, fore_aft_gain_px, lateral_gain_pz, lateral_gain_vz
  std::string unit;         ///< "s" on a velocity, "1" on a position
  std::string description;  ///< what the gain relates, in words
  double own = 0;           ///< fitted on the motion's steps
  double reference = 0;     ///< the reference model's
  int n = 0;                ///< steps of this stance leg in the motion's fit
};

/// The motion's own strategy: the Wang-type model fitted on @p steps (any steps, pushed ones included),
/// its four main gains per stance leg (fore-aft on v_x and p_x, lateral on p_z and v_z) beside
/// @p reference's. @param own_fit if not null, receives the whole fit (its R^2 and the other gains).
/// @throws InputError if a stance leg has fewer than @p min_steps_per_leg steps, or the fit fails
/// (rank-deficient inputs: e.g. a perfectly periodic gait, whose steps are all the same).
std::vector<StrategyGain> compareFootPlacementStrategy(const FootPlacementModel& reference, const std::vector<Step>& steps,
                                                       int min_steps_per_leg, FootPlacementModel* own_fit = nullptr);

}  // namespace exoguard::validation
