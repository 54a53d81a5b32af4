// Named, typed fields in a byte string with a trailing checksum (checkpoints, exported policies).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace exoguard::learning {

/// FNV-1a 64-bit hash of `bytes` [Fowler, Noll & Vo], used as the file checksum, with offset basis
/// 1469598103934665603 rather than the published 14695981039346656037 (a digit short; every file
/// written so far uses it, so readers must too: see exported_policy.h).
std::uint64_t calcFnv1a64(const char* data, std::size_t size);

/// Appends fields, each [u16 name length][name][u8 type][u64 count][count values], little-endian.
class FieldWriter {
 public:
  /// Starts with `magic` (raw bytes) and a u32 format version.
  FieldWriter(const std::string& magic, std::uint32_t version);
  void writeInt(const std::string& name, std::int64_t value);
  void writeDouble(const std::string& name, double value);
  void writeInts(const std::string& name, const std::vector<std::int64_t>& values);
  void writeDoubles(const std::string& name, const Eigen::VectorXd& values);
  void writeFloats(const std::string& name, const Eigen::VectorXf& values);
  void writeBytes(const std::string& name, const std::string& bytes);
  /// The bytes with the checksum appended (u64 FNV-1a of everything before it).
  std::string finish() const;

 private:
  void writeHeader(const std::string& name, std::uint8_t type, std::uint64_t count);
  std::string m_bytes;
};

/// Reads what FieldWriter wrote, in the same order, checking every name, type and count.
/// Errors name the source (a file name) and the field: "checkpoint 'ckpt.bin': field
/// 'adam.m': expected 1234 values, found 1200".
class FieldReader {
 public:
  /// Checks the magic, the checksum and that the version is in [minVersion, maxVersion].
  /// @param kind e.g. "checkpoint", used in messages. @throws std::runtime_error.
  FieldReader(std::string bytes, const std::string& magic, std::uint32_t maxVersion,
              std::string kind, std::string source);
  std::uint32_t getVersion() const { return m_version; }
  std::int64_t readInt(const std::string& name);
  double readDouble(const std::string& name);
  std::vector<std::int64_t> readInts(const std::string& name);
  /// @param expectedCount −1 for any.
  Eigen::VectorXd readDoubles(const std::string& name, std::int64_t expectedCount = -1);
  Eigen::VectorXf readFloats(const std::string& name, std::int64_t expectedCount = -1);
  std::string readBytes(const std::string& name);
  /// @throws if bytes are left before the checksum.
  void expectEnd();
  /// An error naming the source and `field`.
  std::runtime_error makeError(const std::string& field, const std::string& what) const;

 private:
  std::uint64_t readHeader(const std::string& name, std::uint8_t type, std::size_t elementSize);
  void readRaw(void* out, std::size_t size, const std::string& field);
  std::string m_bytes, m_kind, m_source;
  std::size_t m_pos = 0, m_end = 0;
  std::uint32_t m_version = 0;
};

}  // namespace exoguard::learning
