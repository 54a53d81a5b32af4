// The one exception type for bad user input (files, flags, configs). The CLI maps it to exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace exoguard {

/// Bad input: the message names the source (file/flag), the field, the value received and what
/// was expected, e.g. "model.toml: body 'thigh_l' mass_kg = -1: expected > 0 kg".
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace exoguard
