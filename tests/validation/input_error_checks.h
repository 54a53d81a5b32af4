#pragma once
// Helpers of the validation tests that check bad input: a scratch file with given text, and a call
// that must throw an InputError naming every one of some fragments (file, field, value...).
// Include after test_paths.h (which must be included in exactly one translation unit per module).
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_paths.h"
#include "validation/errors.h"

namespace exoguard::validation::test {

inline std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = scratchPath(name);
  std::ofstream(p) << text;
  return p;
}

// Runs f, expects an InputError whose message contains every one of the fragments.
template <class F>
void expectInputError(F f, const std::vector<std::string>& fragments) {
  try {
    f();
    BOOST_ERROR("expected an InputError containing '" + fragments.front() + "'");
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const auto& s : fragments) BOOST_TEST(m.find(s) != std::string::npos, "'" << s << "' not in: " << m);
  }
}

}  // namespace exoguard::validation::test
