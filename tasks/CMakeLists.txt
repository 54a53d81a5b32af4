# tasks/ — what the person is asked to do and how it is judged: the environments, rewards, gates,
# data sets and policy loaders built on rl/ and the one control step of controllers/.
add_subdirectory(cartpole)
add_subdirectory(walk)
add_subdirectory(recovery)
add_subdirectory(falls)
