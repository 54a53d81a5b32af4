# exoguard::validation — see the folder's README section in the top-level README.
add_library(exoguard_validation INTERFACE)
add_library(exoguard::validation ALIAS exoguard_validation)
