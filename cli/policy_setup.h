// Where the commands find the shipped walking policy (loaded by learning/walking_policy.h).
#pragma once

#include <string>

#include "tasks/walk/walking_policy.h"

namespace exoguard::cli {

/// The shipped walking policy, trained/walk under the data root, if one is there (its policy.exgp
/// exists), else "": the default walker of simulate, validate, evaluate, dataset and stability.
std::string shippedWalkingPolicy();

}  // namespace exoguard::cli
