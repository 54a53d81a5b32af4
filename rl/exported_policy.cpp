#include "rl/exported_policy.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace exoguard::learning {
namespace {

std::uint64_t fnv1a64(const char* data, std::size_t size) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t end, const std::string& source)
      : m_bytes(bytes), m_end(end), m_source(source) {}
  template <class T>
  T read(const char* field) {
    T v;
    take(&v, sizeof(T), field);
    return v;
  }
  void take(void* out, std::size_t size, const char* field) {
    if (m_pos + size > m_end) throw error(field, "unexpected end of file");
    std::memcpy(out, m_bytes.data() + m_pos, size);
    m_pos += size;
  }
  Eigen::VectorXf readFloats(std::size_t count, const char* field) {
    Eigen::VectorXf v(count);
    take(v.data(), count * 4, field);
    return v;
  }
  std::runtime_error error(const std::string& field, const std::string& what) const {
    return std::runtime_error("exported policy '" + m_source + "': field '" + field + "': " + what);
  }
  std::size_t getPosition() const { return m_pos; }
  void skip(std::size_t n) { m_pos += n; }

 private:
  const std::string& m_bytes;
  std::size_t m_end, m_pos = 0;
  const std::string& m_source;
};

}  // namespace

ExportedPolicy ExportedPolicy::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("exported policy '" + path + "': cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

ExportedPolicy ExportedPolicy::parse(const std::string& bytes, const std::string& source) {
  static const char kMagic[] = "EXGPOLCY";
  if (bytes.size() < 8 + 4 + 8 || bytes.compare(0, 8, kMagic) != 0)
    throw std::runtime_error("exported policy '" + source +
                             "': field 'magic': not an exported policy file");
  const std::size_t end = bytes.size() - 8;
  Cursor c(bytes, end, source);
  c.skip(8);
  const auto version = c.read<std::uint32_t>("version");
  if (version != 1 && version != 2)
    throw c.error("version", "version " + std::to_string(version) +
                                 " is not supported (this build reads versions 1 and 2)");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + end, 8);
  if (fnv1a64(bytes.data(), end) != stored)
    throw c.error("checksum", "checksum mismatch: the file is corrupt or truncated");
  ExportedPolicy p;
  if (version >= 2) {
    p.m_trainingIteration = c.read<std::int64_t>("training_iteration");
    if (p.m_trainingIteration < -1)
      throw c.error("training_iteration", std::to_string(p.m_trainingIteration) + " (expected -1 or >= 0)");
  }
  const auto n = c.read<std::uint32_t>("observation_size");
  const auto k = c.read<std::uint32_t>("action_size");
  const auto layers = c.read<std::uint32_t>("layer_count");
  if (n < 1 || k < 1 || layers < 1 || layers > 64)
    throw c.error("layer_count", "sizes out of range (n " + std::to_string(n) + ", k " +
                                     std::to_string(k) + ", layers " + std::to_string(layers) + ")");
  Eigen::Index count = 0;
  for (std::uint32_t l = 0; l <= layers; ++l) {
    const auto s = c.read<std::uint32_t>("layer_sizes");
    if (s < 1 || s > 65536) throw c.error("layer_sizes", "width " + std::to_string(s) + " out of range");
    p.m_sizes.push_back(int(s));
    if (l > 0) {
      p.m_offsets.push_back(count);
      count += Eigen::Index(p.m_sizes[l]) * p.m_sizes[l - 1] + p.m_sizes[l];
    }
  }
  if (p.m_sizes.front() != int(n) || p.m_sizes.back() != int(k))
    throw c.error("layer_sizes", "first/last width differ from observation/action size");
  p.m_mean = c.readFloats(n, "normalizer.mean");
  p.m_invStd = c.readFloats(n, "normalizer.inv_std");
  p.m_clip = c.read<float>("normalizer.clip");
  p.m_theta = c.readFloats(std::size_t(count), "parameters");
  p.m_logStd = c.readFloats(k, "log_std");
  if (c.getPosition() != end) throw c.error("end", "unexpected bytes after the last field");
  int widest = 0;
  for (int s : p.m_sizes) widest = std::max(widest, s);
  p.m_work0.resize(widest);
  p.m_work1.resize(widest);
  return p;
}

void ExportedPolicy::calcAction(const float* observation, float* action) const {
  const int n = getObservationSize();
  Eigen::Map<const Eigen::VectorXf> o(observation, n);
  m_work0.head(n) = ((o - m_mean).cwiseProduct(m_invStd)).cwiseMax(-m_clip).cwiseMin(m_clip);
  const int L = int(m_offsets.size());
  Eigen::VectorXf* in = &m_work0;
  Eigen::VectorXf* out = &m_work1;
  for (int l = 0; l < L; ++l) {
    const int nIn = m_sizes[l], nOut = m_sizes[l + 1];
    Eigen::Map<const Eigen::MatrixXf> W(m_theta.data() + m_offsets[l], nOut, nIn);
    Eigen::Map<const Eigen::VectorXf> b(m_theta.data() + m_offsets[l] + Eigen::Index(nOut) * nIn, nOut);
    if (l + 1 == L) {
      Eigen::Map<Eigen::VectorXf> a(action, nOut);
      a.noalias() = W * in->head(nIn);
      a += b;
      return;
    }
    out->head(nOut).noalias() = W * in->head(nIn);
    out->head(nOut) = (out->head(nOut) + b).array().tanh().matrix();
    std::swap(in, out);
  }
}

Eigen::VectorXf ExportedPolicy::calcAction(const Eigen::VectorXf& observation) const {
  if (observation.size() != getObservationSize())
    throw std::invalid_argument("ExportedPolicy::calcAction: observation has " +
                                std::to_string(observation.size()) + " entries, expected " +
                                std::to_string(getObservationSize()));
  Eigen::VectorXf a(getActionSize());
  calcAction(observation.data(), a.data());
  return a;
}

}  // namespace exoguard::learning
