# exoguard::config — how every library reads and writes files: the project's input error, the one
# strict TOML reader (file:line: [table] key = value: expected range), the one data-path function
# and atomic writes (a file appears whole or not at all). No Simbody, no Eigen.
exoguard_library(config
  SOURCES
    strict_toml.cpp
    data_paths.cpp
    atomic_file.cpp
  DEPS
    tomlplusplus::tomlplusplus
    fmt::fmt
)
