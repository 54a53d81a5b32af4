# exoguard::rl — reinforcement learning with no physics: Eigen MLPs, the Gaussian policy, PPO with
# GAE and Adam, MPI rollouts, checkpoints, training logs and the exported policy format. It must
# not reach Simbody (checked below); environments come from tasks/.
exoguard_library(rl
  SOURCES
    adam.cpp
    bench.cpp
    binary_io.cpp
    checkpoint.cpp
    exported_policy.cpp
    gae.cpp
    gaussian_policy.cpp
    gradient_clipping.cpp
    learning_curve_figure.cpp
    lr_schedule.cpp
    mlp.cpp
    mpi_context.cpp
    policy_evaluation.cpp
    policy_export.cpp
    ppo_config.cpp
    ppo_loss.cpp
    ppo_trainer.cpp
    ppo_update.cpp
    rollout.cpp
    running_normalizer.cpp
    training_log.cpp
    value_network.cpp
  DEPS
    exoguard::config
    Eigen3::Eigen
    MPI::MPI_CXX
    nlohmann_json::nlohmann_json
    tomlplusplus::tomlplusplus
    fmt::fmt
)
if(GNUPLOT_EXECUTABLE)
  target_compile_definitions(exoguard_rl PRIVATE EXOGUARD_GNUPLOT="${GNUPLOT_EXECUTABLE}")
endif()
exoguard_assert_no_simbody(exoguard_rl)
