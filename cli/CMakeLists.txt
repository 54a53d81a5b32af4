# the exoguard program
