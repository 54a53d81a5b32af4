#pragma once
// Scratch paths for the validation tests: unique per process, so that two builds running the same
// tests at once (ctest -j, or two build folders) never share files; removed when the test module
// ends unless EXOGUARD_KEEP_TEST_OUTPUT is set (to look at the reports). Test DATA comes from
// EXOGUARD_SOURCE_DIR, never from here or the working directory.
// Include in exactly one translation unit per test module (it registers a global fixture).
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace exoguard::validation::test {

inline std::string scratchPrefix() { return "exoguard_test_" + std::to_string(::getpid()) + "_"; }

inline std::filesystem::path scratchPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / (scratchPrefix() + name);
}

struct ScratchCleanup {
  ~ScratchCleanup() {
    if (std::getenv("EXOGUARD_KEEP_TEST_OUTPUT")) return;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path(), ec))
      if (e.path().filename().string().rfind(scratchPrefix(), 0) == 0) std::filesystem::remove_all(e.path(), ec);
  }
};

}  // namespace exoguard::validation::test

using ExoguardScratchCleanup = exoguard::validation::test::ScratchCleanup;
BOOST_TEST_GLOBAL_FIXTURE(ExoguardScratchCleanup);
