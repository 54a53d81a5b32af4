# exoguard::tasks_cartpole — a Simbody cart-pole: the environment PPO is tested on.
exoguard_library(tasks_cartpole
  SOURCES
    cartpole_env.cpp
  DEPS
    exoguard::rl
    SimTKsimbody
)
