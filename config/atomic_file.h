// Whole-file reads and crash-safe writes.
#pragma once

#include <filesystem>
#include <string>

namespace exoguard {

/// Writes `bytes` to `path` atomically: to "<path>.tmp" first, fsync, then rename(2) over `path`,
/// so that a reader (or a run killed at any instant) sees the old file or the new one, never a
/// part. @throws std::runtime_error naming the file on any I/O error.
void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes);

/// The whole content of `path`. @throws std::runtime_error naming the file if it cannot be read.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace exoguard
