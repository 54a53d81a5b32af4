#pragma once
/// @file experiment_suites.h
/// The paper's four experiments [Kumar et al. 2020, Sec. V-B/C] as suites of `exoguard validate`:
///   stability  regions without and with the default device (imu+encoder, sagittal); area change (paper +35 %)
///   timing     regions with the device at 10/30/60/90 % of the left swing (paper: largest at 30 %, smallest
///              at 90 %, ~28 % apart) and the COM velocity over five gait cycles around one push per timing
///   torques    hip torques over random 200-800 N pushes at 30 % of the left gait cycle: human alone, human
///              with device, device alone (mean and 3 sigma), the device's 30 N m limit
///   design     regions of the six devices imu/encoder/imu+encoder x sagittal/sagittal+frontal
///   older      the young and the older person, each with its walker and default device, with and without it
/// Every suite states the paper's finding beside ours and checks agreement; a missing or unusable policy
/// or device directory is a failed check naming it (experiment_inputs_available), never a crash or a skip.
/// The simulations run in Suite::run(), so unselected suites cost nothing.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "validation/report.h"
#include "experiments/stability_experiment.h"

namespace exoguard::validation {

struct ExperimentSuiteOptions {
  std::string walk_policy;  ///< walking policy directory; "" = dataPath("trained/walk")
  /// The person the walker runs on; unset: the one it was trained on (loadWalkerPolicy).
  std::optional<model::HumanProfile> human_profile;
  std::string device;       ///< the default device; "" = getDeviceDir(device_root, "imu+encoder", "sagittal")
  std::string device_root;  ///< parent of the design suite's six devices; "" = dataPath("trained")
  /// Every region's search (directions, resolution, max, settle, warm-up, threads). Its timing and
  /// phase are set by each suite: 30 % of the left swing (stability, design), 10/30/60/90 % (timing).
  RegionExperimentOptions region;
  double stability_phase_pct = 30.0;          ///< % of the left swing for the stability and design suites
  /// Onsets of the stability suite: its with/without pair at this many successive left swings (the
  /// first after region.warmup), the paper check on the mean of their area changes. 4 since session
  /// 17: the walker's region alone moved by 65 % between four swings while the default device's
  /// change moved by a few points (validation/README.md, "One saved state is one sample"), so one
  /// onset gives a number without its spread. The timing and design suites keep one by default
  /// (timing_onsets, design_onsets).
  int stability_onsets = 4;
  /// Onsets of the timing suite: each timing's region at this many successive left swings (the
  /// warm-ups of the walker alone, as for the stability suite), its checks on the mean areas. 1 by
  /// default: 4 regions a timing cost about 20 minutes more on two cores.
  int timing_onsets = 1;
  /// Onsets of the design suite: the walker's and each device's region at this many successive left
  /// swings, its findings on the mean areas and the per-direction mean boundaries. 1 by default: 4
  /// would add about 35 minutes on two cores.
  int design_onsets = 1;
  /// The older suite: the older person's walker ("" = dataPath("trained/walk-older")), its default device
  /// ("" = getDeviceDir(older_device_root, "imu+encoder", "sagittal")) and the root of its devices
  /// ("" = dataPath("trained/older")), and its onsets (each person's with/without pair at this many
  /// successive left swings). The young person is walk_policy with device.
  std::string older_walk_policy, older_device, older_device_root;
  int older_onsets = 4;
  std::vector<double> timing_phases_pct{10, 30, 60, 90};
  double timing_push_N = 300.0;               ///< COM-velocity push of the timing suite, forward, 40 ms
  int torque_trials = 50;
  double torque_min_N = 200.0, torque_max_N = 800.0;
  double torque_direction_max_deg = 90.0;     ///< directions uniform in [-max, max] (the training distribution)
  double torque_phase_pct = 30.0;             ///< % of the left gait cycle
  double torque_push_duration = 0.040;        ///< [s]
  unsigned long long seed = 9;                ///< of the torque trials' pushes
};

/// DIR/recovery-SENSORS-ACTUATION, e.g. trained/recovery-imu+encoder-sagittal.
std::string getDeviceDir(const std::string& root, const std::string& sensors, const std::string& actuation);

/// The five suites, named stability, timing, torques, design and older. They share the regions they have in
/// common (the same walker, device and search): each is computed by the first suite that needs it and
/// reused by the others, whose wall-time metric says so. Run them one after another (not concurrently).
std::vector<std::shared_ptr<const Suite>> makeExperimentSuites(const ExperimentSuiteOptions& options);

}  // namespace exoguard::validation
