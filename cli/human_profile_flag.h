// --human-profile: which person a command simulates (model/human_profile.h). Every command that
// builds a model takes it; given, it overrides the profile a walking policy was trained on (its
// [env] human_profile) or a config names.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "model/human_profile.h"

namespace exoguard::cli {

struct HumanProfileFlag {
    std::string value;  ///< empty: not given
    void add(CLI::App& cmd) {
        cmd.add_option("--human-profile", value,
                       "The person: paper (the paper's ideal joint servos), young or older (human strength, "
                       "activation and reflex delay; model/README.md). Default: the walking policy's, else young")
            ->check(CLI::IsMember({"paper", "young", "older"}));
    }
    std::optional<model::HumanProfile> get() const {
        if (value.empty()) return std::nullopt;
        return model::parseHumanProfile(value, "--human-profile");
    }
};

}  // namespace exoguard::cli
