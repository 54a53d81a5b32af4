// Parsing a PpoConfig from an already-parsed TOML table (for callers with a larger file).
#pragma once

#include "learning/ppo_config.h"

#include <toml++/toml.h>

#include <string>

namespace exoguard::learning {

/// Parses a PPO config from a TOML table with the sections [training], [ppo], [optimizer],
/// [network], [normalizer] (all optional; missing keys keep their defaults). Strict: an unknown
/// section or key, a wrong type or an out-of-range value throws std::runtime_error naming
/// `sourceName`, the key, the line, the value and the expected range.
/// The CLI may pass a sub-table of a larger file.
PpoConfig parsePpoConfig(const toml::table& table, const std::string& sourceName);

}  // namespace exoguard::learning
