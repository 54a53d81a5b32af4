# exoguard::controllers — what drives the joints and the exo: PD servos, standing balance, clip
# tracking, sensor delay lines, the one control step, the rollout loop and its recorder.
exoguard_library(controllers
  SOURCES
    pd_gains.cpp
    pd_hold_controller.cpp
    clip_tracking_controller.cpp
    control_step.cpp
    rollout.cpp
    trajectory_files.cpp
    motion_bodies.cpp
  DEPS
    exoguard::model
)
