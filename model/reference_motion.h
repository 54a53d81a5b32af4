// The reference walking motion: the DeepMimic walking clip retargeted onto the kima model.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/human_exo_system.h"

namespace exoguard::model {

/// One pose of the reference: pelvis pose and velocity in G, 23 coordinates and speeds.
struct ReferencePose {
    SimTK::Transform X_GP;
    // Zero, not SimTK's default: a Release Simbody leaves a default Vec uninitialised (a debug one
    // NaN), and a pose read before its velocities are differentiated is applied to a State.
    SimTK::SpatialVec V_GP{SimTK::Vec3(0), SimTK::Vec3(0)};  ///< (w_GP_G, v_GP_G)
    std::array<double, HumanExoSystem::kNumActuated> q{}, u{};
};

/// What retargeting did to the clip, for the report.
struct RetargetReport {
    double leg_scale = 1;                   ///< kima leg length / clip leg length
    double period = 0;                      ///< gait cycle [s]
    double stride_length = 0;               ///< pelvis advance per cycle [m]
    double speed = 0;                       ///< [m/s]
    double max_penetration = 0;             ///< deepest contact-sphere penetration [m]
    double max_stance_slide = 0;            ///< largest horizontal travel of a sphere in one contact [m]
    double max_fit_residual = 0;            ///< largest rotation lost fitting 3-DoF clip joints onto
                                            ///< the model's 1-, 2- or 3-DoF joints [rad]
    std::string worst_fit_joint;
};

/// A looping reference motion sampled at clip frames, interpolated in between.
class ReferenceMotion {
public:
    /// Retargets DeepMimic's humanoid3d_walk.txt (JSON; frames of duration, root position, root
    /// quaternion (w,x,y,z), chest, neck, right hip, knee, ankle, shoulder, elbow, left ...).
    /// Joint angles through the joint map (hip->thigh, knee->shank with its sign, ankle->foot,
    /// chest->abdomen+thorax, shoulder->upper arm, elbow->forearm; neck dropped: the head is
    /// welded); root height and stride scaled by the leg-length ratio; velocities by central
    /// differences around the loop. @throws InputError for a malformed file.
    static ReferenceMotion loadDeepMimic(const std::string& path, const HumanExoSystem& system);
    /// Reads a retargeted table written by writeTable() (reference_data/deepmimic_walk/).
    static ReferenceMotion loadTable(const std::string& path, const HumanExoSystem& system);
    /// The same gait with shorter or longer steps at a lower or higher cadence, for a person who walks
    /// differently from the clip (e.g. an older adult: shorter steps at about the same cadence).
    /// @p stride_scale multiplies the pelvis's forward advance along the walking direction and the hip
    /// flexion angles' excursion about their cycle mean, so that the stance foot keeps (to first order)
    /// the ground still; @p cadence_scale divides the frame interval. Velocities, height offset,
    /// contact report and landing phases are re-derived. (1, 1) returns the motion unchanged.
    /// @throws InputError if a scale is outside [0.5, 1.5] (naming @p what).
    ReferenceMotion withGaitScale(const HumanExoSystem& system, double stride_scale, double cadence_scale,
                                  const std::string& what = "gait scale") const;
    /// Writes the frames: time_s, pelvis position (m) and quaternion (w,x,y,z), 23 coordinates (rad).
    void writeTable(const std::string& path) const;
    /// reference_data/deepmimic_walk/walk_retargeted.csv
    static std::string defaultTablePath();

    double getPeriod() const { return m_period; }
    /// Phase in [0, 1) at time t (t = 0 is the clip's first frame).
    double phaseAt(double t) const;
    /// The pose at time t, looping: every cycle advances the pelvis by the stride.
    ReferencePose sample(double t) const;
    const RetargetReport& getReport() const { return m_report; }
    int numFrames() const { return static_cast<int>(m_frames.size()); }
    double getFrameInterval() const { return m_dt; }
    /// Raw clip angles of a 1-DoF joint (knee, elbow) per frame, for tests: [rad].
    const std::vector<std::array<double, 4>>& getClipHingeAngles() const { return m_clipHinges; }
    /// The frames of one cycle (at getFrameInterval() spacing, without the closing frame).
    const std::vector<ReferencePose>& getFrames() const { return m_frames; }
    /// Pelvis advance per cycle, in G.
    SimTK::Vec3 getCycleAdvance() const { return m_cycleAdvance; }
    /// Phase in [0, 1) at which each foot (0 left, 1 right) lands: its first 2 ms of contact (a
    /// sphere in the ground) after its longest time clear of it. -1 for a foot that never leaves
    /// the ground.
    const std::array<double, 2>& getTouchdownPhases() const { return m_touchdownPhase; }

private:
    /// Velocities, penetration and slide from the frames (one cycle plus the closing frame).
    void finish(const HumanExoSystem& system, std::vector<ReferencePose> frames, double dt);
    /// m_touchdownPhase from each foot's contact at instants h apart over one cycle.
    void findTouchdownPhases(const std::array<std::vector<bool>, 2>& contact, double h);
    std::vector<ReferencePose> m_frames;  // one cycle, without the closing frame
    std::vector<std::array<double, 4>> m_clipHinges;  // knee_r, elbow_r, knee_l, elbow_l
    std::vector<std::string> m_coordinateNames;
    double m_dt = 0, m_period = 0;
    SimTK::Vec3 m_cycleAdvance{0};
    std::array<double, 2> m_touchdownPhase{-1, -1};
    RetargetReport m_report;
};

/// Sets `state` to a reference pose (exo assembled). Stage::Velocity.
void applyReferencePose(const HumanExoSystem& system, const ReferencePose& pose, SimTK::State& state);

/// The one start of every walking run: `base` (the system's default state when null) at time 0 in
/// the reference's pose and velocity at clip time `clipTime` [s]. Stage::Velocity.
SimTK::State makeReferenceStartState(const HumanExoSystem& system, const ReferenceMotion& reference, double clipTime,
                                     const SimTK::State* base = nullptr);

}  // namespace exoguard::model
