#pragma once
/// @file errors.h
/// The one exception type of exoguard::validation for bad user input (files, fields, values).
/// `exoguard validate` maps it to exit code 2. Internal invariants use EXOGUARD_VALIDATION_DEMAND.

#include <stdexcept>
#include <string>

#include "config/input_error.h"

namespace exoguard::validation {

/// Bad input: a file, a field or a value that the caller supplied. The message names the file
/// (and line or column where there is one), the field, the value received and what was expected.
/// The project's one bad-input type, so that every command maps it to exit 2.
using InputError = exoguard::InputError;

/// Thrown by EXOGUARD_VALIDATION_DEMAND: a bug in ExoGuard, not in the input.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace exoguard::validation

/// Always-on internal assertion (never compiled away).
#define EXOGUARD_VALIDATION_DEMAND(cond)                                                        \
  do {                                                                                          \
    if (!(cond))                                                                                \
      throw ::exoguard::validation::InternalError(std::string(__FILE__) + ":" +                 \
                                                  std::to_string(__LINE__) + ": failed: " #cond); \
  } while (false)
