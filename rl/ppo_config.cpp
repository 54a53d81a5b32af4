#include "rl/ppo_config.h"
#include "rl/ppo_config_toml.h"

#include "config/input_error.h"
#include "config/strict_toml.h"

#include <sstream>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace exoguard::learning {
namespace {

/// Reads one [section] of a PPO config through the project's strict TOML reader
/// (config/strict_toml.h): every key of the section must be one of `known`, and every error names
/// the file, line, section, key, the value received and what was expected.
class SectionReader {
 public:
  SectionReader(const toml::table& table, const std::string& section, const std::string& source,
                std::vector<std::string> known)
      : m_table(table, source, "[" + section + "]"), m_known(std::move(known)) {}
  /// Throws InputError naming the first key of the section that no read* call asked for.
  void finish() const { m_table.finish(m_known); }

  void readDouble(const char* key, double& out, double lo, double hi, bool loOpen, bool hiOpen) {
    if (!m_table.has(key)) return;
    const double v = m_table.requireDouble(key);
    const bool ok = (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    if (!ok)
      throw InputError(fmt::format("{} = {}: expected {}{}, {}{}", m_table.where(key), v, loOpen ? "(" : "[", lo, hi,
                                   hiOpen ? ")" : "]"));
    out = v;
  }

  template <class Int>
  void readInt(const char* key, Int& out, std::int64_t lo, std::int64_t hi) {
    out = Int(m_table.getInteger(key, static_cast<long long>(out), lo, hi));
  }

  void readBool(const char* key, bool& out) { out = m_table.getBool(key, out); }

  std::string readString(const char* key, const std::string& fallback) { return m_table.getString(key, fallback); }
  /// Returns the index of the chosen string in `choices`, or -1 when the key is absent.
  int readChoice(const char* key, const std::vector<std::string>& choices) {
    if (!m_table.has(key)) return -1;
    const std::string quoted = fmt::format("one of \"{}\"", fmt::join(choices, "\", \""));
    const toml::node* node = m_table.find(key);
    if (!node->is_string()) throw InputError(fmt::format("{}: expected {}", m_table.where(key), quoted));
    const std::string v = *node->value<std::string>();
    for (std::size_t c = 0; c < choices.size(); ++c)
      if (v == choices[c]) return int(c);
    throw InputError(fmt::format("{} = \"{}\": expected {}", m_table.where(key), v, quoted));
  }

  void readWidths(const char* key, std::vector<int>& out) {
    const toml::node* node = m_table.find(key);
    if (!node) return;
    const toml::array* arr = node->as_array();
    if (!arr || arr->empty())
      throw InputError(fmt::format("{}: expected a non-empty array of layer widths, e.g. [64, 64]", m_table.where(key)));
    std::vector<int> widths;
    for (const auto& element : *arr) {
      auto i = element.value_exact<std::int64_t>();
      if (!i || *i < 1 || *i > 4096)
        throw InputError(fmt::format("{}: expected every width an integer in [1, 4096]", m_table.where(key)));
      widths.push_back(int(*i));
    }
    out = std::move(widths);
  }

 private:
  StrictTable m_table;
  std::vector<std::string> m_known;
};

const toml::table& sectionOf(StrictTable& root, const char* name, const toml::table& empty) {
  const toml::node* node = root.find(name);
  if (!node) return empty;
  if (!node->is_table())
    throw InputError(fmt::format("{}: expected a table [{}]", root.where(name), name));
  return *node->as_table();
}

}  // namespace

PpoConfig parsePpoConfig(const toml::table& root, const std::string& source,
                         const std::vector<std::string>& otherSections) {
  const std::vector<std::string> sections{"training", "ppo", "optimizer", "network", "normalizer"};
  StrictTable top(root, source, "");
  for (const auto& other : otherSections) top.ignore(other);  // their owners read them strictly
  const toml::table empty;
  PpoConfig c;
  {
    SectionReader r(sectionOf(top, "training", empty), "training", source,
                    {"seed", "total_samples", "samples_per_iteration", "checkpoint_every", "keep_policy_every",
                     "init_checkpoint"});
    std::int64_t seed = std::int64_t(c.seed);
    r.readInt("seed", seed, 0, std::numeric_limits<std::int64_t>::max());
    c.seed = std::uint64_t(seed);
    r.readInt("total_samples", c.totalSamples, 1, std::int64_t(1) << 50);
    r.readInt("samples_per_iteration", c.samplesPerIteration, 1, 100'000'000);
    r.readInt("checkpoint_every", c.checkpointEvery, 1, 1'000'000);
    r.readInt("keep_policy_every", c.keepPolicyEvery, 0, 1'000'000);
    c.initCheckpoint = r.readString("init_checkpoint", c.initCheckpoint);
    r.finish();
  }
  {
    SectionReader r(sectionOf(top, "ppo", empty), "ppo", source,
                    {"epochs", "minibatch_size", "gamma", "gae_lambda", "clip_ratio",
                     "value_loss_coef", "entropy_coef", "max_grad_norm", "target_kl", "kl_stop",
                     "normalize_advantages", "mirror_augmentation", "mirror_loss_weight",
                     "action_noise_correlation", "asymmetric_critic"});
    r.readInt("epochs", c.epochs, 1, 1000);
    r.readInt("minibatch_size", c.minibatchSize, 1, 100'000'000);
    r.readDouble("gamma", c.gamma, 0, 1, false, false);
    r.readDouble("gae_lambda", c.gaeLambda, 0, 1, false, false);
    r.readDouble("clip_ratio", c.clipRatio, 0, 1, true, true);
    r.readDouble("value_loss_coef", c.valueLossCoef, 0, 1000, false, false);
    r.readDouble("entropy_coef", c.entropyCoef, 0, 1, false, false);
    r.readDouble("max_grad_norm", c.maxGradNorm, 0, 1e6, true, false);
    r.readDouble("target_kl", c.targetKl, 0, 10, false, false);
    const int klStop = r.readChoice("kl_stop", {"epoch", "minibatch"});
    if (klStop >= 0) c.klStop = KlStop(klStop);
    r.readBool("normalize_advantages", c.normalizeAdvantages);
    r.readBool("mirror_augmentation", c.mirrorAugmentation);
    r.readDouble("mirror_loss_weight", c.mirrorLossWeight, 0, 1e4, false, false);
    r.readDouble("action_noise_correlation", c.actionNoiseCorrelation, 0, 1, false, true);
    r.readBool("asymmetric_critic", c.asymmetricCritic);
    r.finish();
  }
  {
    SectionReader r(sectionOf(top, "optimizer", empty), "optimizer", source,
                    {"learning_rate", "lr_schedule", "lr_final_fraction", "desired_kl",
                     "lr_min", "lr_max", "lr_adapt", "adam_beta1", "adam_beta2", "adam_epsilon"});
    r.readDouble("learning_rate", c.learningRate, 0, 1, true, false);
    const int schedule = r.readChoice("lr_schedule", {"constant", "linear", "adaptive_kl"});
    if (schedule >= 0) c.lrSchedule = LrSchedule(schedule);
    r.readDouble("lr_final_fraction", c.lrFinalFraction, 0, 1, false, false);
    r.readDouble("desired_kl", c.adaptiveLr.desiredKl, 0, 1, true, false);
    r.readDouble("lr_min", c.adaptiveLr.minRate, 0, 1, true, false);
    r.readDouble("lr_max", c.adaptiveLr.maxRate, 0, 1, true, false);
    const int adapt = r.readChoice("lr_adapt", {"minibatch", "update"});
    if (adapt >= 0) c.lrAdapt = LrAdapt(adapt);
    r.readDouble("adam_beta1", c.adamBeta1, 0, 1, false, true);
    r.readDouble("adam_beta2", c.adamBeta2, 0, 1, false, true);
    r.readDouble("adam_epsilon", c.adamEpsilon, 0, 1, true, true);
    r.finish();
  }
  {
    SectionReader r(sectionOf(top, "network", empty), "network", source,
                    {"policy_hidden", "value_hidden", "init_log_std", "precision"});
    r.readWidths("policy_hidden", c.policyHidden);
    r.readWidths("value_hidden", c.valueHidden);
    // Up to e^5 (about 150): actions are in the env's units, e.g. N m for the recovery device.
  r.readDouble("init_log_std", c.initLogStd, -10, 5, false, false);
    const int precision = r.readChoice("precision", {"float", "double"});
    if (precision >= 0) c.precision = Precision(precision);
    r.finish();
  }
  {
    SectionReader r(sectionOf(top, "normalizer", empty), "normalizer", source,
                    {"enabled", "clip"});
    r.readBool("enabled", c.normalizeObservations);
    r.readDouble("clip", c.observationClip, 0, 1e6, true, false);
    r.finish();
  }
  std::vector<std::string> known;
  for (const auto& k : sections) known.push_back("[" + k + "]");
  for (const auto& k : otherSections) known.push_back("[" + k + "]");  // the task's, e.g. [env], [curriculum]
  top.finish(known);
  validatePpoConfig(c, source);
  return c;
}

void validatePpoConfig(const PpoConfig& c, const std::string& source) {
  if (c.lrSchedule == LrSchedule::kAdaptiveKl &&
      !(c.adaptiveLr.minRate <= c.learningRate && c.learningRate <= c.adaptiveLr.maxRate))
    throw InputError(fmt::format(
        "config '{}': [optimizer] learning_rate = {} is outside [lr_min, lr_max] = [{}, {}]; "
        "expected lr_min <= learning_rate <= lr_max for lr_schedule = \"adaptive_kl\"",
        source, c.learningRate, c.adaptiveLr.minRate, c.adaptiveLr.maxRate));
  if (c.minibatchSize > c.samplesPerIteration)
    throw InputError(fmt::format(
        "config '{}': [ppo] minibatch_size = {} exceeds [training] samples_per_iteration = {}; "
        "expected minibatch_size <= samples_per_iteration",
        source, c.minibatchSize, c.samplesPerIteration));
  if (c.asymmetricCritic && c.mirrorAugmentation)
    throw InputError(fmt::format(
        "config '{}': [ppo] asymmetric_critic = true with mirror_augmentation = true; the mirrored "
        "samples have no mirrored privileged inputs: expected at most one of them",
        source));
  if (c.keepPolicyEvery % c.checkpointEvery != 0)
    throw InputError(fmt::format(
        "config '{}': [training] keep_policy_every = {} is not a multiple of checkpoint_every = {}; "
        "policies are kept at checkpoints",
        source, c.keepPolicyEvery, c.checkpointEvery));
}

void requireTrainingConfigTables(const std::filesystem::path& path, const std::vector<std::string>& tables) {
  const toml::table root = parseTomlFile(path.string());
  const toml::table* training = root["training"].as_table();
  if (!training || !training->contains("total_samples"))
    throw InputError(fmt::format("{}: [training] total_samples is missing: expected the run's sample budget (an empty "
                                 "or truncated config would train with defaults)",
                                 path.string()));
  for (const auto& t : tables)
    if (!root[t].as_table())
      throw InputError(fmt::format("{}: [{}] is missing: expected the task's table (an empty or truncated config "
                                   "would train with defaults)",
                                   path.string(), t));
}

PpoConfig loadPpoConfig(const std::filesystem::path& path,
                        const std::vector<std::string>& otherSections) {
  return parsePpoConfig(parseTomlFile(path.string()), path.string(), otherSections);
}

std::string formatPpoConfig(const PpoConfig& c) {
  auto num = [](double v) { return fmt::format("{:.17g}", v); };
  auto widths = [](const std::vector<int>& w) { return fmt::format("[{}]", fmt::join(w, ", ")); };
  std::string s;
  s += fmt::format("[training]\nseed = {}\ntotal_samples = {}\nsamples_per_iteration = {}\n"
                   "checkpoint_every = {}\nkeep_policy_every = {}\n",
                   c.seed, c.totalSamples, c.samplesPerIteration, c.checkpointEvery, c.keepPolicyEvery);
  if (!c.initCheckpoint.empty()) {
    toml::table t;
    t.insert("init_checkpoint", c.initCheckpoint);
    std::ostringstream line;
    line << t;  // toml++ quotes and escapes the path
    s += line.str() + "\n";
  }
  s += "\n";
  s += fmt::format("[ppo]\nepochs = {}\nminibatch_size = {}\ngamma = {}\ngae_lambda = {}\n"
                   "clip_ratio = {}\nvalue_loss_coef = {}\nentropy_coef = {}\nmax_grad_norm = {}\n"
                   "target_kl = {}\nkl_stop = \"{}\"\nnormalize_advantages = {}\nmirror_augmentation = {}\n"
                   "mirror_loss_weight = {}\naction_noise_correlation = {}\nasymmetric_critic = {}\n\n",
                   c.epochs, c.minibatchSize, num(c.gamma), num(c.gaeLambda), num(c.clipRatio),
                   num(c.valueLossCoef), num(c.entropyCoef), num(c.maxGradNorm), num(c.targetKl),
                   c.klStop == KlStop::kMinibatch ? "minibatch" : "epoch",
                   c.normalizeAdvantages, c.mirrorAugmentation, num(c.mirrorLossWeight),
                   num(c.actionNoiseCorrelation), c.asymmetricCritic);
  const char* schedule = c.lrSchedule == LrSchedule::kLinear       ? "linear"
                         : c.lrSchedule == LrSchedule::kAdaptiveKl ? "adaptive_kl"
                                                                   : "constant";
  s += fmt::format("[optimizer]\nlearning_rate = {}\nlr_schedule = \"{}\"\nlr_final_fraction = {}\n"
                   "desired_kl = {}\nlr_min = {}\nlr_max = {}\nlr_adapt = \"{}\"\n"
                   "adam_beta1 = {}\nadam_beta2 = {}\nadam_epsilon = {}\n\n",
                   num(c.learningRate), schedule, num(c.lrFinalFraction), num(c.adaptiveLr.desiredKl),
                   num(c.adaptiveLr.minRate), num(c.adaptiveLr.maxRate),
                   c.lrAdapt == LrAdapt::kUpdate ? "update" : "minibatch", num(c.adamBeta1),
                   num(c.adamBeta2), num(c.adamEpsilon));
  s += fmt::format("[network]\npolicy_hidden = {}\nvalue_hidden = {}\ninit_log_std = {}\n"
                   "precision = \"{}\"\n\n",
                   widths(c.policyHidden), widths(c.valueHidden), num(c.initLogStd),
                   c.precision == Precision::kFloat ? "float" : "double");
  s += fmt::format("[normalizer]\nenabled = {}\nclip = {}\n", c.normalizeObservations,
                   num(c.observationClip));
  return s;
}

}  // namespace exoguard::learning
