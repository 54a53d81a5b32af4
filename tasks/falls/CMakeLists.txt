# exoguard::tasks_falls — pushed-walking states labelled fell/recovered, and training and scoring
# the fall predictor on them.
exoguard_library(tasks_falls
  SOURCES
    fall_dataset.cpp
    fall_predictor_training.cpp
  DEPS
    exoguard::tasks_walk
    exoguard::predictor
)
