// Unit tests: the PPO config parser is strict and its messages name the file, key, line, value
// and range; formatPpoConfig() round-trips.
#define BOOST_TEST_MODULE rl_config
#include <boost/test/unit_test.hpp>

#include "config/input_error.h"
#include "rl/ppo_config.h"
#include "tests/scratch_dir.h"

using namespace exoguard::learning;
using exoguard::learning::test::contains;
using exoguard::learning::test::ScratchDir;

namespace {
std::string errorOf(const std::filesystem::path& path) {
  try {
    loadPpoConfig(path);
  } catch (const exoguard::InputError& e) {  // bad input, not an internal error
    return e.what();
  }
  return "(no error)";
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_full_config_is_read) {
  ScratchDir dir("config_full");
  const auto path = dir.write("ppo.toml", R"([training]
seed = 7
total_samples = 100000
samples_per_iteration = 2048
checkpoint_every = 5
keep_policy_every = 50
[ppo]
epochs = 4
minibatch_size = 128
gamma = 0.98
gae_lambda = 0.9
clip_ratio = 0.15
value_loss_coef = 1
entropy_coef = 0.001
max_grad_norm = 1.0
target_kl = 0.02
normalize_advantages = false
mirror_loss_weight = 2.5
action_noise_correlation = 0.8
asymmetric_critic = true
[optimizer]
learning_rate = 1e-3
lr_schedule = "constant"
lr_final_fraction = 0.5
[network]
policy_hidden = [128, 128]
value_hidden = [64, 64, 32]
init_log_std = -1.0
precision = "float"
[normalizer]
enabled = false
clip = 5.0
)");
  const PpoConfig c = loadPpoConfig(path);
  BOOST_CHECK_EQUAL(c.seed, 7u);
  BOOST_CHECK_EQUAL(c.totalSamples, 100000);
  BOOST_CHECK_EQUAL(c.getIterationCount(), 49);
  BOOST_CHECK_EQUAL(c.epochs, 4);
  BOOST_CHECK_EQUAL(c.valueLossCoef, 1.0);  // an integer is accepted for a real
  BOOST_CHECK_EQUAL(c.clipRatio, 0.15);
  BOOST_CHECK(!c.normalizeAdvantages);
  BOOST_CHECK_EQUAL(c.mirrorLossWeight, 2.5);
  BOOST_CHECK_EQUAL(c.actionNoiseCorrelation, 0.8);
  BOOST_CHECK(c.asymmetricCritic);
  BOOST_CHECK(!PpoConfig{}.asymmetricCritic);  // off by default: the runs before are unchanged
  BOOST_CHECK_EQUAL(c.keepPolicyEvery, 50);
  BOOST_CHECK(c.lrSchedule == LrSchedule::kConstant);
  BOOST_CHECK((c.valueHidden == std::vector<int>{64, 64, 32}));
  BOOST_CHECK(c.precision == Precision::kFloat);
  BOOST_CHECK(!c.normalizeObservations);
  BOOST_CHECK_EQUAL(c.observationClip, 5.0);

  // Round trip through the text written next to checkpoints.
  const PpoConfig back = loadPpoConfig(dir.write("back.toml", formatPpoConfig(c)));
  BOOST_CHECK_EQUAL(formatPpoConfig(back), formatPpoConfig(c));
  BOOST_CHECK_EQUAL(back.adamEpsilon, c.adamEpsilon);
  BOOST_CHECK_EQUAL(back.entropyCoef, c.entropyCoef);
  BOOST_CHECK_EQUAL(back.mirrorLossWeight, 2.5);
  BOOST_CHECK_EQUAL(back.actionNoiseCorrelation, 0.8);
  BOOST_CHECK(back.asymmetricCritic);
  BOOST_CHECK_EQUAL(back.keepPolicyEvery, 50);
}

BOOST_AUTO_TEST_CASE(an_empty_file_gives_the_defaults) {
  ScratchDir dir("config_empty");
  const PpoConfig c = loadPpoConfig(dir.write("empty.toml", ""));
  BOOST_CHECK_EQUAL(formatPpoConfig(c), formatPpoConfig(PpoConfig{}));
}

BOOST_AUTO_TEST_CASE(unknown_keys_are_errors_that_name_key_file_and_line) {
  ScratchDir dir("config_unknown");
  const auto path = dir.write("typo.toml", "[ppo]\nepochs = 3\nclip_ration = 0.2\n");
  const std::string e = errorOf(path);
  BOOST_TEST_MESSAGE(e);
  BOOST_CHECK(contains(e, "unknown key 'clip_ration'"));
  BOOST_CHECK(contains(e, "[ppo]"));
  BOOST_CHECK(contains(e, path.string() + ":3:"));  // FILE:LINE, the one message format
  BOOST_CHECK(contains(e, "clip_ratio"));  // lists the known keys as a hint
  const std::string e2 = errorOf(dir.write("section.toml", "[optimiser]\nlearning_rate = 1e-3\n"));
  BOOST_CHECK(contains(e2, "unknown key 'optimiser'"));
}

BOOST_AUTO_TEST_CASE(sections_of_other_components_are_skipped_only_when_named) {
  ScratchDir dir("config_shared");
  const auto path = dir.write("walk.toml", "[env]\nclip = \"deepmimic\"\n[ppo]\nepochs = 2\n");
  BOOST_CHECK_EQUAL(loadPpoConfig(path, {"env"}).epochs, 2);
  BOOST_CHECK(contains(errorOf(path), "unknown key 'env'"));
}

BOOST_AUTO_TEST_CASE(out_of_range_values_name_field_value_and_range) {
  ScratchDir dir("config_range");
  const std::string e = errorOf(dir.write("range.toml", "[ppo]\n\nclip_ratio = 1.5\n"));
  BOOST_TEST_MESSAGE(e);
  BOOST_CHECK(contains(e, "range.toml:3: [ppo] clip_ratio = 1.5: expected (0, 1)"));
  const std::string e2 = errorOf(dir.write("epochs.toml", "[ppo]\nepochs = 0\n"));
  BOOST_CHECK(contains(e2, "epochs = 0") && contains(e2, "[1, 1000]"));
  const std::string e3 = errorOf(dir.write("width.toml", "[network]\npolicy_hidden = [64, 0]\n"));
  BOOST_CHECK(contains(e3, "policy_hidden") && contains(e3, "[1, 4096]"));
  const std::string e4 = errorOf(dir.write("choice.toml", "[network]\nprecision = \"half\"\n"));
  BOOST_CHECK(contains(e4, "\"half\"") && contains(e4, "\"float\", \"double\""));
  const std::string e5 =
      errorOf(dir.write("cross.toml", "[training]\nsamples_per_iteration = 64\n[ppo]\nminibatch_size = 128\n"));
  BOOST_CHECK(contains(e5, "minibatch_size = 128") && contains(e5, "samples_per_iteration = 64"));
  const std::string e7 =
      errorOf(dir.write("keep.toml", "[training]\ncheckpoint_every = 5\nkeep_policy_every = 12\n"));
  BOOST_CHECK(contains(e7, "keep_policy_every = 12") && contains(e7, "checkpoint_every = 5"));
  const std::string e6 = errorOf(dir.write("rho.toml", "[ppo]\naction_noise_correlation = 1.0\n"));
  BOOST_CHECK(contains(e6, "action_noise_correlation = 1") && contains(e6, "[0, 1)"));
  const std::string e8 =
      errorOf(dir.write("asym.toml", "[ppo]\nasymmetric_critic = true\nmirror_augmentation = true\n"));
  BOOST_CHECK(contains(e8, "asymmetric_critic = true") && contains(e8, "mirror_augmentation = true") &&
              contains(e8, "asym.toml"));
  BOOST_CHECK(contains(errorOf(dir.write("asym_type.toml", "[ppo]\nasymmetric_critic = 1\n")), "asymmetric_critic"));
}

BOOST_AUTO_TEST_CASE(the_adaptive_kl_schedule_is_read_checked_and_round_trips) {
  ScratchDir dir("config_adaptive");
  const auto path = dir.write("adaptive.toml",
                              "[optimizer]\nlearning_rate = 1e-4\nlr_schedule = \"adaptive_kl\"\n"
                              "desired_kl = 0.02\nlr_min = 1e-6\nlr_max = 1e-3\nlr_adapt = \"update\"\n");
  const PpoConfig c = loadPpoConfig(path);
  BOOST_CHECK(c.lrSchedule == LrSchedule::kAdaptiveKl);
  BOOST_CHECK_EQUAL(c.adaptiveLr.desiredKl, 0.02);
  BOOST_CHECK_EQUAL(c.adaptiveLr.minRate, 1e-6);
  BOOST_CHECK_EQUAL(c.adaptiveLr.maxRate, 1e-3);
  BOOST_CHECK(c.lrAdapt == LrAdapt::kUpdate);
  const PpoConfig back = loadPpoConfig(dir.write("back.toml", formatPpoConfig(c)));
  BOOST_CHECK(back.lrSchedule == LrSchedule::kAdaptiveKl);
  BOOST_CHECK_EQUAL(back.adaptiveLr.desiredKl, 0.02);
  BOOST_CHECK_EQUAL(back.adaptiveLr.maxRate, 1e-3);
  BOOST_CHECK(back.lrAdapt == LrAdapt::kUpdate);
  const std::string e = errorOf(dir.write("outside.toml",
                                          "[optimizer]\nlearning_rate = 1e-2\nlr_schedule = \"adaptive_kl\"\n"
                                          "lr_max = 1e-3\n"));
  BOOST_TEST_MESSAGE(e);
  BOOST_CHECK(contains(e, "learning_rate = 0.01") && contains(e, "lr_max") && contains(e, "adaptive_kl"));
  const PpoConfig m = loadPpoConfig(dir.write("kl.toml", "[ppo]\ntarget_kl = 0.02\nkl_stop = \"minibatch\"\n"));
  BOOST_CHECK(m.klStop == KlStop::kMinibatch);
  BOOST_CHECK(loadPpoConfig(dir.write("kl_back.toml", formatPpoConfig(m))).klStop == KlStop::kMinibatch);
  BOOST_CHECK(PpoConfig{}.klStop == KlStop::kEpoch);
  const std::string e3 = errorOf(dir.write("kl_bad.toml", "[ppo]\nkl_stop = \"update\"\n"));
  BOOST_CHECK(contains(e3, "\"update\"") && contains(e3, "\"epoch\", \"minibatch\""));
  const std::string e2 = errorOf(dir.write("zero.toml", "[optimizer]\ndesired_kl = 0\n"));
  BOOST_CHECK(contains(e2, "desired_kl = 0") && contains(e2, "(0, 1]"));
}

BOOST_AUTO_TEST_CASE(wrong_types_and_syntax_errors_are_reported) {
  ScratchDir dir("config_types");
  const std::string e = errorOf(dir.write("type.toml", "[ppo]\nepochs = \"ten\"\n"));
  BOOST_CHECK(contains(e, "epochs") && contains(e, "string") && contains(e, "an integer"));
  const std::string e2 = errorOf(dir.write("syntax.toml", "[ppo]\nepochs = = 3\n"));
  BOOST_TEST_MESSAGE(e2);
  BOOST_CHECK(contains(e2, "syntax error") && contains(e2, "syntax.toml:2:"));
  const std::string e3 = errorOf(dir.path() / "missing.toml");
  BOOST_CHECK(contains(e3, "missing.toml"));
}
