// Checks of flag values shared by the commands, beyond what CLI11's types give.
#pragma once

#include <algorithm>
#include <filesystem>
#include <thread>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::cli {

/// Threads a parallel command uses on each of `ranks` processes when not told: the machine's cores
/// shared among the ranks on it (at least 1, at most 64).
inline int defaultThreadsPerRank(int ranks) {
    const unsigned hw = std::thread::hardware_concurrency();
    return std::clamp(static_cast<int>(hw ? hw : 1) / std::max(ranks, 1), 1, 64);
}

/// A seed or count given as a non-negative integer: CLI11 would wrap "-1" into an unsigned
/// 2^64 - 1 without a word; this refuses it (bad input, exit 2) with the flag's value.
inline CLI::Validator nonNegativeInteger() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
                return "'" + text + "': expected an integer >= 0";
            return "";
        },
        "INT>=0");
}

/// Checks, before any work, that `dir` (the value of `flag`) can be an output directory: an
/// existing directory, or one that can be created. A directory created to find out is removed
/// again, so nothing is left behind. @throws InputError naming the flag and the path.
inline void checkOutputDirectory(const std::string& flag, const std::string& dir) {
    namespace fs = std::filesystem;
    if (dir.empty()) return;
    std::error_code ec;
    const fs::path p(dir);
    if (fs::exists(p, ec)) {
        if (!fs::is_directory(p, ec))
            throw InputError(fmt::format("{} {}: exists and is not a directory: expected a directory to write into", flag, dir));
        return;
    }
    fs::path first = p;  // the outermost folder that does not exist yet
    while (first.has_parent_path() && first.parent_path() != first && !fs::exists(first.parent_path(), ec))
        first = first.parent_path();
    fs::create_directories(p, ec);
    if (ec)
        throw InputError(fmt::format("{} {}: cannot be created ({}): expected a writable location", flag, dir,
                                     ec.message()));
    fs::remove_all(first, ec);
}

}  // namespace exoguard::cli
