# exoguard::learning — see the folder's README section in the top-level README.
add_library(exoguard_learning INTERFACE)
add_library(exoguard::learning ALIAS exoguard_learning)
