#include "rl/checkpoint.h"

#include "config/atomic_file.h"
#include "rl/binary_io.h"

#include <stdexcept>

namespace exoguard::learning {
namespace {
const std::string kMagic = "EXGCKPT\n";

std::vector<std::int64_t> toInts(const std::vector<int>& v) { return {v.begin(), v.end()}; }

std::vector<int> toWidths(FieldReader& r, const std::string& name) {
  std::vector<int> out;
  for (auto w : r.readInts(name)) {
    if (w < 1 || w > 4096) throw r.makeError(name, "width " + std::to_string(w) + " not in [1, 4096]");
    out.push_back(int(w));
  }
  return out;
}

std::int64_t paramCount(int in, const std::vector<int>& hidden, int out) {
  std::int64_t n = 0;
  int prev = in;
  for (int w : hidden) {
    n += std::int64_t(w) * prev + w;
    prev = w;
  }
  return n + std::int64_t(out) * prev + out;
}
}  // namespace

std::string encodeCheckpoint(const TrainingCheckpoint& c) {
  FieldWriter w(kMagic, kCheckpointVersion);
  w.writeInt("precision", std::int64_t(c.precision));
  w.writeInt("observation_size", c.observationSize);
  w.writeInt("action_size", c.actionSize);
  w.writeInt("critic_observation_size", c.criticObservationSize);
  w.writeInts("policy_hidden", toInts(c.policyHidden));
  w.writeInts("value_hidden", toInts(c.valueHidden));
  w.writeInt("rank_count", c.rankCount);
  w.writeInt("iteration", c.iteration);
  w.writeInt("samples_done", c.samplesDone);
  w.writeDouble("wall_time_s", c.wallTime_s);
  w.writeDoubles("policy.parameters", c.policyParameters);
  w.writeDoubles("value.parameters", c.valueParameters);
  w.writeDoubles("adam.m", c.adamFirstMoment);
  w.writeDoubles("adam.v", c.adamSecondMoment);
  w.writeInt("adam.t", c.adamStepCount);
  w.writeDouble("adam.rate", c.adaptiveLearningRate);
  w.writeDouble("normalizer.count", c.normalizerCount);
  w.writeDoubles("normalizer.mean", c.normalizerMean);
  w.writeDoubles("normalizer.m2", c.normalizerM2);
  w.writeBytes("rng.update", c.updateRngState);
  for (std::size_t r = 0; r < c.rolloutRngStates.size(); ++r)
    w.writeBytes("rng.rollout." + std::to_string(r), c.rolloutRngStates[r]);
  w.writeBytes("config", c.configToml);
  if (!c.envStates.empty() && c.envStates.size() != c.rolloutRngStates.size())
    throw std::invalid_argument("encodeCheckpoint: " + std::to_string(c.envStates.size()) + " env states for " +
                                std::to_string(c.rolloutRngStates.size()) + " ranks");
  for (std::size_t r = 0; r < c.rolloutRngStates.size(); ++r)
    w.writeBytes("env.rank." + std::to_string(r), c.envStates.empty() ? std::string() : c.envStates[r]);
  return w.finish();
}

TrainingCheckpoint decodeCheckpoint(std::string bytes, const std::string& source) {
  FieldReader r(std::move(bytes), kMagic, kCheckpointVersion, "checkpoint", source);
  TrainingCheckpoint c;
  const auto precision = r.readInt("precision");
  if (precision != 0 && precision != 1)
    throw r.makeError("precision", "value " + std::to_string(precision) + ", expected 0 (float) or 1 (double)");
  c.precision = Precision(precision);
  c.observationSize = int(r.readInt("observation_size"));
  c.actionSize = int(r.readInt("action_size"));
  if (c.observationSize < 1 || c.actionSize < 1)
    throw r.makeError("observation_size", "sizes must be >= 1");
  if (r.getVersion() >= 3) c.criticObservationSize = int(r.readInt("critic_observation_size"));
  if (c.criticObservationSize < 0)
    throw r.makeError("critic_observation_size", "value " + std::to_string(c.criticObservationSize) + ", expected >= 0");
  const int valueInputs = c.observationSize + c.criticObservationSize;
  c.policyHidden = toWidths(r, "policy_hidden");
  c.valueHidden = toWidths(r, "value_hidden");
  c.rankCount = int(r.readInt("rank_count"));
  if (c.rankCount < 1) throw r.makeError("rank_count", "value " + std::to_string(c.rankCount) + ", expected >= 1");
  c.iteration = r.readInt("iteration");
  c.samplesDone = r.readInt("samples_done");
  if (c.iteration < 0 || c.samplesDone < 0) throw r.makeError("iteration", "negative counter");
  c.wallTime_s = r.readDouble("wall_time_s");
  const auto nPolicy = paramCount(c.observationSize, c.policyHidden, c.actionSize) + c.actionSize;
  const auto nValue = paramCount(valueInputs, c.valueHidden, 1);
  c.policyParameters = r.readDoubles("policy.parameters", nPolicy);
  c.valueParameters = r.readDoubles("value.parameters", nValue);
  c.adamFirstMoment = r.readDoubles("adam.m", nPolicy + nValue);
  c.adamSecondMoment = r.readDoubles("adam.v", nPolicy + nValue);
  c.adamStepCount = r.readInt("adam.t");
  if (r.getVersion() >= 2) c.adaptiveLearningRate = r.readDouble("adam.rate");
  c.normalizerCount = r.readDouble("normalizer.count");
  c.normalizerMean = r.readDoubles("normalizer.mean", valueInputs);
  c.normalizerM2 = r.readDoubles("normalizer.m2", valueInputs);
  c.updateRngState = r.readBytes("rng.update");
  for (int k = 0; k < c.rankCount; ++k)
    c.rolloutRngStates.push_back(r.readBytes("rng.rollout." + std::to_string(k)));
  c.configToml = r.readBytes("config");
  for (int k = 0; k < c.rankCount; ++k)
    c.envStates.push_back(r.getVersion() >= 4 ? r.readBytes("env.rank." + std::to_string(k)) : std::string());
  r.expectEnd();
  return c;
}

void writeCheckpoint(const TrainingCheckpoint& checkpoint, const std::filesystem::path& path) {
  writeFileAtomically(path, encodeCheckpoint(checkpoint));
}

TrainingCheckpoint readCheckpoint(const std::filesystem::path& path) {
  return decodeCheckpoint(readWholeFile(path), path.string());
}

}  // namespace exoguard::learning
