// Unit tests: the checkpoint format round-trips bit for bit, is written atomically, and a bad,
// corrupt or unknown-version file gives an error naming the file and the field; the exported
// policy reproduces the policy mean.
#define BOOST_TEST_MODULE rl_checkpoint
#include <boost/test/unit_test.hpp>

#include "config/atomic_file.h"
#include "rl/binary_io.h"
#include "rl/checkpoint.h"
#include "rl/exported_policy.h"
#include "rl/gaussian_policy.h"
#include "rl/policy_export.h"
#include "tests/scratch_dir.h"

#include <cmath>
#include <cstring>
#include <random>

using namespace exoguard::learning;
using exoguard::learning::test::contains;
using exoguard::learning::test::ScratchDir;

namespace {

/// n standard normal draws from `rng`.
Eigen::VectorXd randomVector(std::mt19937_64& rng, Eigen::Index n) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n);
  for (auto& x : v) x = normal(rng);
  return v;
}

TrainingCheckpoint makeCheckpoint() {
  std::mt19937_64 rng(5);
  auto random = [&](Eigen::Index n) { return randomVector(rng, n); };
  TrainingCheckpoint c;
  c.precision = Precision::kFloat;
  c.observationSize = 3;
  c.actionSize = 2;
  c.policyHidden = {4};
  c.valueHidden = {5, 2};
  c.rankCount = 2;
  c.iteration = 12;
  c.samplesDone = 12 * 512;
  c.wallTime_s = 3.25;
  const Eigen::Index nP = (3 * 4 + 4) + (4 * 2 + 2) + 2, nV = (3 * 5 + 5) + (5 * 2 + 2) + (2 + 1);
  c.policyParameters = random(nP);
  c.valueParameters = random(nV);
  c.adamFirstMoment = random(nP + nV);
  c.adamSecondMoment = random(nP + nV).cwiseAbs();
  c.adamStepCount = 96;
  c.adaptiveLearningRate = 2.5e-4;
  c.normalizerCount = 6144;
  c.normalizerMean = random(3);
  c.normalizerM2 = random(3).cwiseAbs();
  std::mt19937_64 a(1), b(2);
  a.discard(17);
  std::ostringstream sa, sb;
  sa << a;
  sb << b;
  c.updateRngState = sa.str();
  c.rolloutRngStates = {sa.str(), sb.str()};
  c.configToml = formatPpoConfig(PpoConfig{});
  return c;
}

std::string errorOfDecode(std::string bytes, const std::string& name) {
  try {
    decodeCheckpoint(std::move(bytes), name);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

// The bytes of `c` as an older version wrote them, field by field: version 1 had no "adam.rate",
// versions 1 and 2 no "critic_observation_size", versions 1 to 3 no "env.rank.K". Frozen here so that a change to the current
// encoder cannot silently change what old files are.
std::string encodeAsVersion(const TrainingCheckpoint& c, std::uint32_t version) {
  FieldWriter w("EXGCKPT\n", version);
  w.writeInt("precision", std::int64_t(c.precision));
  w.writeInt("observation_size", c.observationSize);
  w.writeInt("action_size", c.actionSize);
  if (version >= 3) w.writeInt("critic_observation_size", c.criticObservationSize);
  w.writeInts("policy_hidden", {4});
  w.writeInts("value_hidden", {5, 2});
  w.writeInt("rank_count", c.rankCount);
  w.writeInt("iteration", c.iteration);
  w.writeInt("samples_done", c.samplesDone);
  w.writeDouble("wall_time_s", c.wallTime_s);
  w.writeDoubles("policy.parameters", c.policyParameters);
  w.writeDoubles("value.parameters", c.valueParameters);
  w.writeDoubles("adam.m", c.adamFirstMoment);
  w.writeDoubles("adam.v", c.adamSecondMoment);
  w.writeInt("adam.t", c.adamStepCount);
  if (version >= 2) w.writeDouble("adam.rate", c.adaptiveLearningRate);
  w.writeDouble("normalizer.count", c.normalizerCount);
  w.writeDoubles("normalizer.mean", c.normalizerMean);
  w.writeDoubles("normalizer.m2", c.normalizerM2);
  w.writeBytes("rng.update", c.updateRngState);
  w.writeBytes("rng.rollout.0", c.rolloutRngStates[0]);
  w.writeBytes("rng.rollout.1", c.rolloutRngStates[1]);
  w.writeBytes("config", c.configToml);
  // Version 4 and later write the env states here; an older file ends.
  return w.finish();
}

}  // namespace

BOOST_AUTO_TEST_CASE(checkpoint_round_trips_bit_for_bit) {
  ScratchDir dir("ckpt_roundtrip");
  const TrainingCheckpoint c = makeCheckpoint();
  const auto path = dir.path() / "checkpoint.bin";
  writeCheckpoint(c, path);
  BOOST_CHECK(!std::filesystem::exists(path.string() + ".tmp"));  // renamed, not left behind
  const TrainingCheckpoint d = readCheckpoint(path);
  BOOST_CHECK(d.policyParameters == c.policyParameters);  // exact equality
  BOOST_CHECK(d.valueParameters == c.valueParameters);
  BOOST_CHECK(d.adamFirstMoment == c.adamFirstMoment);
  BOOST_CHECK(d.adamSecondMoment == c.adamSecondMoment);
  BOOST_CHECK(d.normalizerMean == c.normalizerMean && d.normalizerM2 == c.normalizerM2);
  BOOST_CHECK_EQUAL(d.normalizerCount, c.normalizerCount);
  BOOST_CHECK_EQUAL(d.iteration, 12);
  BOOST_CHECK_EQUAL(d.samplesDone, 12 * 512);
  BOOST_CHECK_EQUAL(d.adamStepCount, 96);
  BOOST_CHECK_EQUAL(d.adaptiveLearningRate, 2.5e-4);
  BOOST_CHECK(d.precision == Precision::kFloat);
  BOOST_CHECK((d.valueHidden == std::vector<int>{5, 2}));
  BOOST_CHECK_EQUAL(d.rolloutRngStates.size(), 2u);
  BOOST_CHECK_EQUAL(d.rolloutRngStates[1], c.rolloutRngStates[1]);
  BOOST_CHECK_EQUAL(d.updateRngState, c.updateRngState);
  BOOST_CHECK_EQUAL(d.configToml, c.configToml);
  // Overwriting is atomic too: the new content replaces the old one.
  TrainingCheckpoint c2 = c;
  c2.iteration = 13;
  writeCheckpoint(c2, path);
  BOOST_CHECK_EQUAL(readCheckpoint(path).iteration, 13);
}

// A version-1 file (before "adam.rate", the adaptive learning rate) still loads: the runs of
// trained/ were checkpointed in it. Written field by field as version 1 wrote them.
BOOST_AUTO_TEST_CASE(version_1_checkpoints_load_without_an_adaptive_rate) {
  const TrainingCheckpoint c = makeCheckpoint();
  const std::string v1 = encodeAsVersion(c, 1);
  const TrainingCheckpoint d = decodeCheckpoint(v1, "v1.bin");
  BOOST_CHECK(d.policyParameters == c.policyParameters);
  BOOST_CHECK_EQUAL(d.adamStepCount, 96);
  BOOST_CHECK(std::isnan(d.adaptiveLearningRate));
  BOOST_CHECK_EQUAL(d.configToml, c.configToml);
  BOOST_CHECK_EQUAL(d.criticObservationSize, 0);
  BOOST_CHECK_EQUAL(d.envStates.size(), 2u);
  BOOST_CHECK(d.envStates[0].empty() && d.envStates[1].empty());
  // The current version writes the field, "critic_observation_size" (version 3) and one empty
  // "env.rank.K" per rank (version 4): its encoding is longer by exactly those fields (name
  // length, name, type, count, value).
  BOOST_CHECK_EQUAL(encodeCheckpoint(c).size(),
                    v1.size() + (2 + 9 + 1 + 8 + 8) + (2 + 23 + 1 + 8 + 8) + 2 * (2 + 10 + 1 + 8 + 0));
}

// A version-2 file (the runs of trained/ from session 9 on) loads with no critic inputs; its
// sizes are those of a plain critic.
BOOST_AUTO_TEST_CASE(version_2_checkpoints_load_with_a_plain_critic) {
  const TrainingCheckpoint c = makeCheckpoint();
  const TrainingCheckpoint d = decodeCheckpoint(encodeAsVersion(c, 2), "v2.bin");
  BOOST_CHECK_EQUAL(d.criticObservationSize, 0);
  BOOST_CHECK(d.valueParameters == c.valueParameters);
  BOOST_CHECK_EQUAL(d.adaptiveLearningRate, 2.5e-4);
  BOOST_CHECK(d.normalizerM2 == c.normalizerM2);
}

// Version 4: each rank's env state (Environment::getResumeState()) round-trips bit for bit, and a
// version-3 file (the walker runs before it) loads with empty ones.
BOOST_AUTO_TEST_CASE(env_states_round_trip_and_version_3_files_have_none) {
  TrainingCheckpoint c = makeCheckpoint();
  c.envStates = {std::string("bank\n3\n1 0\n", 12), std::string("\0\xff binary", 9)};
  const TrainingCheckpoint d = decodeCheckpoint(encodeCheckpoint(c), "v4.bin");
  BOOST_CHECK(d.envStates == c.envStates);
  const TrainingCheckpoint old = decodeCheckpoint(encodeAsVersion(c, 3), "v3.bin");
  BOOST_CHECK_EQUAL(old.envStates.size(), 2u);
  BOOST_CHECK(old.envStates[0].empty() && old.envStates[1].empty());
  BOOST_CHECK(old.policyParameters == c.policyParameters);
  TrainingCheckpoint wrong = c;
  wrong.envStates.pop_back();
  BOOST_CHECK_THROW(encodeCheckpoint(wrong), std::invalid_argument);
}

// With m privileged critic inputs the value network has n + m inputs and the normaliser n + m
// components; both round-trip, and sizes of the plain critic are an error naming the field.
BOOST_AUTO_TEST_CASE(critic_inputs_size_the_value_network_and_the_normaliser) {
  TrainingCheckpoint c = makeCheckpoint();
  c.criticObservationSize = 2;  // value network 5 -> 5 -> 2 -> 1
  const Eigen::Index nP = c.policyParameters.size(), nV = (5 * 5 + 5) + (5 * 2 + 2) + (2 + 1);
  std::mt19937_64 rng(9);
  auto random = [&](Eigen::Index n) { return randomVector(rng, n); };
  c.valueParameters = random(nV);
  c.adamFirstMoment = random(nP + nV);
  c.adamSecondMoment = random(nP + nV).cwiseAbs();
  c.normalizerMean = random(5);
  c.normalizerM2 = random(5).cwiseAbs();
  const TrainingCheckpoint d = decodeCheckpoint(encodeCheckpoint(c), "critic.bin");
  BOOST_CHECK_EQUAL(d.criticObservationSize, 2);
  BOOST_CHECK_EQUAL(d.observationSize, 3);
  BOOST_CHECK(d.valueParameters == c.valueParameters);
  BOOST_CHECK(d.normalizerMean == c.normalizerMean && d.normalizerM2 == c.normalizerM2);
  TrainingCheckpoint plainSizes = makeCheckpoint();
  plainSizes.criticObservationSize = 2;
  const std::string e = errorOfDecode(encodeCheckpoint(plainSizes), "sizes.bin");
  BOOST_TEST_MESSAGE(e);
  BOOST_CHECK(contains(e, "'sizes.bin'") && contains(e, "'value.parameters'"));
  TrainingCheckpoint negative = c;
  negative.criticObservationSize = -1;
  BOOST_CHECK(contains(errorOfDecode(encodeCheckpoint(negative), "neg.bin"), "'critic_observation_size'"));
}

BOOST_AUTO_TEST_CASE(corrupt_checkpoints_are_errors_naming_file_and_field) {
  const std::string good = encodeCheckpoint(makeCheckpoint());
  // One flipped bit in the middle.
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  const std::string e1 = errorOfDecode(flipped, "run/checkpoint.bin");
  BOOST_TEST_MESSAGE(e1);
  BOOST_CHECK(contains(e1, "'run/checkpoint.bin'") && contains(e1, "'checksum'"));
  // Truncated.
  const std::string e2 = errorOfDecode(good.substr(0, good.size() - 100), "cut.bin");
  BOOST_CHECK(contains(e2, "'cut.bin'") && contains(e2, "checksum"));
  // Wrong magic.
  const std::string e3 = errorOfDecode("PK\x03\x04 something else entirely, long enough", "zip.bin");
  BOOST_CHECK(contains(e3, "'zip.bin'") && contains(e3, "'magic'"));
  // Unknown version (with a valid checksum so the version check is what fails).
  std::string v2 = good.substr(0, good.size() - 8);
  const std::uint32_t version = 7;
  std::memcpy(v2.data() + 8, &version, 4);
  const std::uint64_t sum = calcFnv1a64(v2.data(), v2.size());
  v2.append(reinterpret_cast<const char*>(&sum), 8);
  const std::string e4 = errorOfDecode(v2, "future.bin");
  BOOST_TEST_MESSAGE(e4);
  BOOST_CHECK(contains(e4, "'future.bin'") && contains(e4, "'version'") && contains(e4, "7"));
  // Inconsistent sizes: a checkpoint whose policy vector is short.
  TrainingCheckpoint bad = makeCheckpoint();
  bad.policyParameters.conservativeResize(bad.policyParameters.size() - 1);
  const std::string e5 = errorOfDecode(encodeCheckpoint(bad), "short.bin");
  BOOST_TEST_MESSAGE(e5);
  BOOST_CHECK(contains(e5, "'policy.parameters'") && contains(e5, "expected 28 values, found 27"));
  // Missing file.
  BOOST_CHECK_EXCEPTION(readCheckpoint("/nonexistent/dir/ckpt.bin"), std::runtime_error,
                        [](const std::exception& e) { return contains(e.what(), "/nonexistent/dir/ckpt.bin"); });
}

BOOST_AUTO_TEST_CASE(exported_policy_reproduces_the_policy_mean) {
  ScratchDir dir("export");
  std::mt19937_64 rng(11);
  GaussianPolicy<double> policy(53, {128, 128}, 23, -0.5);
  policy.initialize(rng);
  std::normal_distribution<double> normal;
  Eigen::VectorXd phi = policy.getParameters();
  for (auto& x : phi) x += 0.05 * normal(rng);  // beyond the tiny initial output layer
  policy.setParameters(phi);
  RunningNormalizer normalizer(53, 4.0);
  Eigen::MatrixXd data(53, 100);
  for (Eigen::Index i = 0; i < data.size(); ++i) data.data()[i] = 2.0 + 3.0 * normal(rng);
  normalizer.update(data);
  const auto path = dir.path() / "policy.exgp";
  writeExportedPolicy(policy, &normalizer, path);
  BOOST_TEST_MESSAGE("exported size " << std::filesystem::file_size(path) << " bytes");
  BOOST_CHECK_LT(std::filesystem::file_size(path), 120'000u);
  const ExportedPolicy exported = ExportedPolicy::load(path.string());
  BOOST_CHECK_EQUAL(exported.getObservationSize(), 53);
  BOOST_CHECK_EQUAL(exported.getActionSize(), 23);
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd o = data.col(i);
    o(0) += 50;  // exercise the clip
    const Eigen::VectorXd expected = policy.calcMean(Eigen::VectorXd(normalizer.normalize(o)));
    const Eigen::VectorXd got = exported.calcAction(Eigen::VectorXf(o.cast<float>())).cast<double>();
    worst = std::max(worst, (expected - got).cwiseAbs().maxCoeff() / (1 + expected.cwiseAbs().maxCoeff()));
  }
  BOOST_TEST_MESSAGE("worst relative difference float vs double " << worst);
  BOOST_CHECK_LT(worst, 1e-4);  // float32 rounding through three layers
  // Corruption is detected and named.
  std::string bytes = exoguard::readWholeFile(path);
  bytes[1000] ^= 1;
  BOOST_CHECK_EXCEPTION(ExportedPolicy::parse(bytes, "dev/policy.exgp"), std::runtime_error,
                        [](const std::exception& e) {
                          return contains(e.what(), "'dev/policy.exgp'") && contains(e.what(), "checksum");
                        });
}
