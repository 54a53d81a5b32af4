// Parsing a PpoConfig from an already-parsed TOML table (for callers with a larger file).
#pragma once

#include "rl/ppo_config.h"

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace exoguard::learning {

/// Parses a PPO config from a TOML table with the sections [training], [ppo], [optimizer],
/// [network], [normalizer] (all optional; missing keys keep their defaults). Strict: an unknown
/// section or key, a wrong type or an out-of-range value throws InputError in the one format of
/// config/strict_toml.h (`sourceName`:LINE: [section] key = VALUE: expected RANGE).
/// A file shared with other components (e.g. the walking env's [env] section) names those
/// sections in `otherSections`: they are skipped here, for their owner to parse strictly; any
/// other unknown top-level key is still an error.
PpoConfig parsePpoConfig(const toml::table& table, const std::string& sourceName,
                         const std::vector<std::string>& otherSections = {});

}  // namespace exoguard::learning
