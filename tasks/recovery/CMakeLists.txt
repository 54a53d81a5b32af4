# exoguard::tasks_recovery — the recovery task on the exo's hip actuators, its gate, the deployed
# recovery controller and device, and pushes drawn near a stability region's boundary.
exoguard_library(tasks_recovery
  SOURCES
    recovery_task.cpp
    recovery_controller.cpp
    recovery_device.cpp
    push_boundary.cpp
  DEPS
    exoguard::tasks_walk
    exoguard::predictor
)
