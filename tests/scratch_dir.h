// A fresh, empty directory per test under the system temp dir, removed at scope exit.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace exoguard::learning::test {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    static std::atomic<int> counter{0};
    m_path = std::filesystem::temp_directory_path() /
             ("exoguard_learning_" + name + "_" + std::to_string(::getpid()) + "_" +
              std::to_string(counter++));
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ec;
    if (!std::getenv("EXOGUARD_KEEP_TEST_FILES")) std::filesystem::remove_all(m_path, ec);
  }
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path write(const std::string& file, const std::string& text) const {
    std::ofstream(m_path / file, std::ios::binary) << text;
    return m_path / file;
  }

 private:
  std::filesystem::path m_path;
};

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace exoguard::learning::test
