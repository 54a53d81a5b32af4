# exoguard::tasks_walk — the walking task (DeepMimic-style imitation), its curriculum, the walking
# policy as a human controller and the one walking-policy loader.
exoguard_library(tasks_walk
  SOURCES
    walk_task.cpp
    walk_schedule.cpp
    walk_curriculum.cpp
    walking_policy.cpp
    walker_scene.cpp
  DEPS
    exoguard::rl
    exoguard::controllers
    SimTKsimbody
)
