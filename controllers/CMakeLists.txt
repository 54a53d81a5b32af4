# exoguard::controllers — see the folder's README section in the top-level README.
add_library(exoguard_controllers INTERFACE)
add_library(exoguard::controllers ALIAS exoguard_controllers)
