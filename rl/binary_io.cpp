#include "rl/binary_io.h"

#include <cstring>
#include <stdexcept>

namespace exoguard::learning {
namespace {
enum FieldType : std::uint8_t { kInt64 = 1, kFloat64 = 2, kFloat32 = 3, kBytes = 4 };
const char* typeName(std::uint8_t t) {
  switch (t) {
    case kInt64: return "int64";
    case kFloat64: return "float64";
    case kFloat32: return "float32";
    case kBytes: return "bytes";
    default: return "unknown";
  }
}
template <class T>
void appendRaw(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
}  // namespace

std::uint64_t calcFnv1a64(const char* data, std::size_t size) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

FieldWriter::FieldWriter(const std::string& magic, std::uint32_t version) : m_bytes(magic) {
  appendRaw(m_bytes, version);
}

void FieldWriter::writeHeader(const std::string& name, std::uint8_t type, std::uint64_t count) {
  const auto length = static_cast<std::uint16_t>(name.size());
  appendRaw(m_bytes, length);
  m_bytes += name;
  appendRaw(m_bytes, type);
  appendRaw(m_bytes, count);
}

void FieldWriter::writeInt(const std::string& name, std::int64_t value) {
  writeInts(name, {value});
}
void FieldWriter::writeDouble(const std::string& name, double value) {
  writeDoubles(name, Eigen::VectorXd::Constant(1, value));
}
void FieldWriter::writeInts(const std::string& name, const std::vector<std::int64_t>& values) {
  writeHeader(name, kInt64, values.size());
  m_bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * 8);
}
void FieldWriter::writeDoubles(const std::string& name, const Eigen::VectorXd& values) {
  writeHeader(name, kFloat64, values.size());
  m_bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * 8);
}
void FieldWriter::writeFloats(const std::string& name, const Eigen::VectorXf& values) {
  writeHeader(name, kFloat32, values.size());
  m_bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * 4);
}
void FieldWriter::writeBytes(const std::string& name, const std::string& bytes) {
  writeHeader(name, kBytes, bytes.size());
  m_bytes += bytes;
}
std::string FieldWriter::finish() const {
  std::string out = m_bytes;
  appendRaw(out, calcFnv1a64(m_bytes.data(), m_bytes.size()));
  return out;
}

FieldReader::FieldReader(std::string bytes, const std::string& magic, std::uint32_t maxVersion,
                         std::string kind, std::string source)
    : m_bytes(std::move(bytes)), m_kind(std::move(kind)), m_source(std::move(source)) {
  if (m_bytes.size() < magic.size() + 4 + 8 || m_bytes.compare(0, magic.size(), magic) != 0)
    throw makeError("magic", "not a " + m_kind + " file (wrong magic bytes or too short, " +
                                 std::to_string(m_bytes.size()) + " bytes)");
  m_end = m_bytes.size() - 8;
  std::uint64_t stored;
  std::memcpy(&stored, m_bytes.data() + m_end, 8);
  m_pos = magic.size();
  std::memcpy(&m_version, m_bytes.data() + m_pos, 4);
  m_pos += 4;
  if (m_version < 1 || m_version > maxVersion)
    throw makeError("version", "version " + std::to_string(m_version) +
                                   " is not supported (this build reads versions 1 to " +
                                   std::to_string(maxVersion) + ")");
  if (calcFnv1a64(m_bytes.data(), m_end) != stored)
    throw makeError("checksum", "checksum mismatch: the file is corrupt or truncated");
}

std::runtime_error FieldReader::makeError(const std::string& field, const std::string& what) const {
  return std::runtime_error(m_kind + " '" + m_source + "': field '" + field + "': " + what);
}

void FieldReader::readRaw(void* out, std::size_t size, const std::string& field) {
  if (m_pos + size > m_end) throw makeError(field, "unexpected end of data");
  std::memcpy(out, m_bytes.data() + m_pos, size);
  m_pos += size;
}

std::uint64_t FieldReader::readHeader(const std::string& name, std::uint8_t type,
                                      std::size_t elementSize) {
  std::uint16_t length;
  readRaw(&length, 2, name);
  std::string found(length, '\0');
  readRaw(found.data(), length, name);
  if (found != name) throw makeError(name, "expected this field, found '" + found + "'");
  std::uint8_t foundType;
  readRaw(&foundType, 1, name);
  if (foundType != type)
    throw makeError(name, std::string("expected type ") + typeName(type) + ", found " +
                              typeName(foundType));
  std::uint64_t count;
  readRaw(&count, 8, name);
  if (count > (m_end - m_pos) / elementSize)
    throw makeError(name, "count " + std::to_string(count) + " runs past the end of the data");
  return count;
}

std::int64_t FieldReader::readInt(const std::string& name) {
  const auto v = readInts(name);
  if (v.size() != 1)
    throw makeError(name, "expected 1 value, found " + std::to_string(v.size()));
  return v[0];
}
double FieldReader::readDouble(const std::string& name) { return readDoubles(name, 1)(0); }

std::vector<std::int64_t> FieldReader::readInts(const std::string& name) {
  std::vector<std::int64_t> v(readHeader(name, kInt64, 8));
  readRaw(v.data(), v.size() * 8, name);
  return v;
}
Eigen::VectorXd FieldReader::readDoubles(const std::string& name, std::int64_t expectedCount) {
  const auto count = readHeader(name, kFloat64, 8);
  if (expectedCount >= 0 && count != std::uint64_t(expectedCount))
    throw makeError(name, "expected " + std::to_string(expectedCount) + " values, found " +
                              std::to_string(count));
  Eigen::VectorXd v(count);
  readRaw(v.data(), count * 8, name);
  return v;
}
Eigen::VectorXf FieldReader::readFloats(const std::string& name, std::int64_t expectedCount) {
  const auto count = readHeader(name, kFloat32, 4);
  if (expectedCount >= 0 && count != std::uint64_t(expectedCount))
    throw makeError(name, "expected " + std::to_string(expectedCount) + " values, found " +
                              std::to_string(count));
  Eigen::VectorXf v(count);
  readRaw(v.data(), count * 4, name);
  return v;
}
std::string FieldReader::readBytes(const std::string& name) {
  std::string s(readHeader(name, kBytes, 1), '\0');
  readRaw(s.data(), s.size(), name);
  return s;
}
void FieldReader::expectEnd() {
  if (m_pos != m_end)
    throw makeError("end", std::to_string(m_end - m_pos) + " unexpected bytes after the last field");
}

}  // namespace exoguard::learning
