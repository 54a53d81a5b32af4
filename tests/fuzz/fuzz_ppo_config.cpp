// A training config's PPO sections (rl/ppo_config_toml.h), the task's tables allowed.
#include <toml++/toml.h>

#include "rl/ppo_config_toml.h"
#include "tests/fuzz/fuzz_target.h"

void fuzzOne(const std::string& bytes) {
    (void)exoguard::learning::parsePpoConfig(toml::parse(bytes), "fuzz.toml", {"env", "curriculum", "schedule"});
}
