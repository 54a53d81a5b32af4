#include "rl/ppo_trainer.h"

#include "rl/adam.h"
#include "config/atomic_file.h"
#include "rl/checkpoint.h"
#include "rl/gae.h"
#include "rl/gaussian_policy.h"
#include "rl/learning_curve_figure.h"
#include "rl/mpi_context.h"
#include "rl/policy_export.h"
#include "rl/ppo_update.h"
#include "rl/rollout.h"
#include "rl/value_network.h"
#include "config/input_error.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace exoguard::learning {

class PpoTrainer::Impl {
 public:
  virtual ~Impl() = default;
  virtual TrainingSummary run() = 0;
  virtual Eigen::VectorXd getPolicyParameters() const = 0;
  virtual Eigen::VectorXd getValueParameters() const = 0;
  virtual const RunningNormalizer& getNormalizer() const = 0;
  virtual std::int64_t getIteration() const = 0;
};

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::mt19937_64 makeRng(std::uint64_t seed, std::uint32_t stream, std::uint32_t rank) {
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), stream, rank};
  return std::mt19937_64(seq);
}
std::string rngToString(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}
void rngFromString(std::mt19937_64& rng, const std::string& text, const std::string& field,
                   const std::string& file) {
  std::istringstream is(text);
  is >> rng;
  if (is.fail())
    throw std::runtime_error("checkpoint '" + file + "': field '" + field +
                             "': not a std::mt19937_64 state");
}

template <class Scalar>
class TrainerImpl final : public PpoTrainer::Impl {
 public:
  using Vector = typename Mlp<Scalar>::Vector;
  using Matrix = typename Mlp<Scalar>::Matrix;

  TrainerImpl(EnvironmentFactory factory, PpoConfig config, TrainerOptions options)
      : m_config(std::move(config)), m_options(std::move(options)), m_mpi(MpiContext::get()) {
    validatePpoConfig(m_config, "PpoTrainer config");
    // A config that does not fit the task (or the rank count) is the user's input: InputError,
    // which the program reports as bad input (exit 2), not as an internal failure.
    if (m_config.mirrorAugmentation && (!m_options.mirrorObservation || !m_options.mirrorAction))
      throw InputError(
          "PpoTrainer: [ppo] mirror_augmentation = true, but this task has no mirror maps; "
          "expected mirror_augmentation = false");
    if (m_config.mirrorLossWeight > 0 && (!m_options.mirrorObservation || !m_options.mirrorAction))
      throw InputError(fmt::format(
          "PpoTrainer: [ppo] mirror_loss_weight = {}, but this task has no mirror maps; expected 0",
          m_config.mirrorLossWeight));
    if (m_config.samplesPerIteration < m_mpi.getSize())
      throw InputError(fmt::format(
          "PpoTrainer: [training] samples_per_iteration = {} is less than the {} MPI ranks; "
          "expected at least one sample per rank",
          m_config.samplesPerIteration, m_mpi.getSize()));
    std::string error;
    try {
      m_env = factory(m_mpi.getRank());
      if (!m_env) throw std::runtime_error("the environment factory returned null");
    } catch (const std::exception& e) {
      error = fmt::format("rank {}: {}", m_mpi.getRank(), e.what());
    }
    throwIfAnyRankFailed("building the environment", error);
    m_worker = std::make_unique<RolloutWorker<Scalar>>(*m_env, m_config.actionNoiseCorrelation);
    const int n = m_env->getObservationSize(), k = m_env->getActionSize();
    if (m_config.asymmetricCritic) {
      m_criticSize = m_env->getCriticObservationSize();
      if (m_criticSize < 1)
        throw InputError(
            "PpoTrainer: [ppo] asymmetric_critic = true, but this task gives the critic no privileged "
            "inputs; expected asymmetric_critic = false");
    }
    if (m_config.mirrorLossWeight > 0) m_actionMirror = makeActionMirror(k);
    m_policy = GaussianPolicy<Scalar>(n, m_config.policyHidden, k, Scalar(m_config.initLogStd));
    // The policy is drawn first, so an asymmetric critic leaves the initial policy as it was.
    m_value = ValueNetwork<Scalar>(n + m_criticSize, m_config.valueHidden);
    std::mt19937_64 initRng = makeRng(m_config.seed, 1, 0);
    m_policy.initialize(initRng);
    m_value.initialize(initRng);
    m_adam = Adam<Scalar>(m_policy.getParameterCount() + m_value.getParameterCount(),
                          AdamSettings{m_config.adamBeta1, m_config.adamBeta2, m_config.adamEpsilon});
    m_normalizer = RunningNormalizer(n + m_criticSize, m_config.observationClip);
    m_rolloutRng = makeRng(m_config.seed, 2, std::uint32_t(m_mpi.getRank()));
    m_updateRng = makeRng(m_config.seed, 3, 0);

    const auto ckptPath = PpoTrainer::getCheckpointPath(m_options.outputDir);
    onRoot([&] {
      // Checked before anything is created, so a refused start leaves no directory behind.
      if (m_options.start == StartMode::kFresh && std::filesystem::exists(ckptPath))
        throw InputError("PpoTrainer: '" + ckptPath.string() +
                         "' exists; resume it (--resume) or choose another output directory");
      if (m_options.start == StartMode::kResume && !std::filesystem::exists(ckptPath))
        throw InputError("PpoTrainer: cannot resume: no checkpoint '" + ckptPath.string() + "'");
      std::filesystem::create_directories(m_options.outputDir);
    });
    if (m_options.start == StartMode::kResume) loadCheckpoint(ckptPath);
    else if (!m_config.initCheckpoint.empty()) loadInitialWeights(m_config.initCheckpoint);
    onRoot([&] {
      writeFileAtomically(m_options.outputDir / "config.toml", formatPpoConfig(m_config));
      m_log = std::make_unique<TrainingLog>(
          PpoTrainer::getLogPath(m_options.outputDir),
          m_options.start == StartMode::kResume ? TrainingLog::OpenMode::kResume
                                                : TrainingLog::OpenMode::kFresh,
          m_iteration);
    });
  }

  TrainingSummary run() override {
    const auto sessionStart = Clock::now();
    const double wallBefore = m_wallTime_s;
    const std::int64_t totalIterations = m_config.getIterationCount();
    const int rank = m_mpi.getRank(), size = m_mpi.getSize();
    const int steps = m_config.samplesPerIteration / size +
                      (rank < m_config.samplesPerIteration % size ? 1 : 0);
    TrainingSummary summary;
    summary.lastMeanReturn = std::numeric_limits<double>::quiet_NaN();
    while (m_iteration < totalIterations) {
      IterationLog row;
      const auto t0 = Clock::now();
      row.learningRate = m_config.lrSchedule == LrSchedule::kAdaptiveKl && std::isfinite(m_adaptiveRate)
                             ? m_adaptiveRate
                             : calcLearningRate(m_config.lrSchedule, m_config.learningRate,
                                                m_config.lrFinalFraction, m_samplesDone,
                                                m_config.totalSamples);
      // Rollout and GAE on every rank; an exception on one rank stops all of them.
      std::vector<double> packed;
      std::string error;
      try {
        packed = collectAndPack(steps);
      } catch (const std::exception& e) {
        error = fmt::format("rank {}: {}", rank, e.what());
      }
      throwIfAnyRankFailed("the rollout", error);
      const auto gathered = m_mpi.gatherToRoot(packed);
      row.rolloutTime_s = secondsSince(t0);

      const auto t1 = Clock::now();
      std::vector<double> state;
      onRoot([&] {
        update(gathered, row);
        state = packState();
      });
      m_mpi.broadcastFromRoot(state);
      unpackState(state);
      row.updateTime_s = secondsSince(t1);

      ++m_iteration;
      m_samplesDone += m_config.samplesPerIteration;
      m_wallTime_s = wallBefore + secondsSince(sessionStart);
      row.iteration = m_iteration;
      row.samples = m_samplesDone;
      row.wallTime_s = m_wallTime_s;
      onRoot([&] {
        m_log->append(row);
        if (m_options.progress == ProgressOutput::kTerminal) {
          std::printf("%s\n", formatProgressLine(row, totalIterations).c_str());
          std::fflush(stdout);
        }
      });
      if (std::isfinite(row.meanReturn)) summary.lastMeanReturn = row.meanReturn;
      // Before the checkpoint: what the hook records for the next iteration (a curriculum's level)
      // is in place whenever the checkpoint exists, so a run killed right after it resumes with it.
      if (m_options.onIterationEnd) m_options.onIterationEnd(row);
      if (m_iteration % m_config.checkpointEvery == 0 || m_iteration == totalIterations) {
        saveCheckpoint();
        onRoot([&] {
          writeFigure();
          // The deployable policy of every checkpoint, so a long run can be evaluated (and shipped)
          // while it goes on.
          writeExport();
          if (m_config.keepPolicyEvery > 0 && m_iteration % m_config.keepPolicyEvery == 0) {
            // A copy of the export just written (not a second encoding), renamed into place so that
            // a kill leaves no half-written file.
            const auto kept = PpoTrainer::getKeptPolicyPath(m_options.outputDir, m_iteration);
            const auto tmp = kept.string() + ".tmp";
            std::filesystem::create_directories(kept.parent_path());
            std::filesystem::copy_file(PpoTrainer::getExportedPolicyPath(m_options.outputDir), tmp,
                                       std::filesystem::copy_options::overwrite_existing);
            std::filesystem::rename(tmp, kept);
          }
        });
      }
    }
    std::vector<double> last{summary.lastMeanReturn};
    m_mpi.broadcastFromRoot(last);
    summary.lastMeanReturn = last[0];
    onRoot([&] {
      writeExport();
      nlohmann::json json;
      json["iterations"] = m_iteration;
      json["samples"] = m_samplesDone;
      json["mpi_ranks"] = m_mpi.getSize();
      json["seed"] = m_config.seed;
      json["precision"] = m_config.precision == Precision::kFloat ? "float" : "double";
      json["critic_observation_size"] = m_criticSize;
      if (std::isfinite(summary.lastMeanReturn)) json["last_mean_return"] = summary.lastMeanReturn;
      else json["last_mean_return"] = nullptr;
      json["wall_time_s"] = m_wallTime_s;
      json["exported_policy"] = PpoTrainer::getExportedPolicyPath(m_options.outputDir).filename().string();
      writeFileAtomically(m_options.outputDir / "summary.json", json.dump(2) + "\n");
    });
    summary.iterations = m_iteration;
    summary.samples = m_samplesDone;
    return summary;
  }

  Eigen::VectorXd getPolicyParameters() const override {
    return m_policy.getParameters().template cast<double>();
  }
  Eigen::VectorXd getValueParameters() const override {
    return m_value.getParameters().template cast<double>();
  }
  const RunningNormalizer& getNormalizer() const override { return m_normalizer; }
  std::int64_t getIteration() const override { return m_iteration; }

 private:
  // The normaliser of the policy's inputs: the first n components of m_normalizer.
  RunningNormalizer policyNormalizer() const {
    return m_criticSize == 0 ? m_normalizer : m_normalizer.head(m_policy.getObservationSize());
  }

  // policy.exgp: the policy with its own normaliser (never the critic's inputs).
  void writeExport() const {
    const RunningNormalizer normalizer = policyNormalizer();
    writeExportedPolicy(m_policy, m_config.normalizeObservations ? &normalizer : nullptr,
                        PpoTrainer::getExportedPolicyPath(m_options.outputDir), m_iteration);
  }

  // Layout of one rank's message: T, then the value network's inputs (õ, n×T; with m privileged
  // critic inputs [õ; c̃], (n+m)×T, whose first n rows are the policy's õ), a (k×T), log π (T),
  // Â (T), R (T), normaliser statistics of the raw [o; c] (count, mean n+m, M2 n+m), E,
  // returns (E), lengths (E).
  std::vector<double> collectAndPack(int steps) {
    // Episodes carry over iterations, except after a checkpoint: a resumed run starts fresh
    // episodes there, and so does the uninterrupted one.
    const EpisodeStart start = m_iteration % m_config.checkpointEvery == 0
                                   ? EpisodeStart::kReset
                                   : EpisodeStart::kContinue;
    const RolloutBuffer<Scalar> b =
        m_worker->collect(m_policy, m_value,
                          m_config.normalizeObservations ? &m_normalizer : nullptr, steps,
                          m_rolloutRng, start);
    const GaeResult gae =
        calcGae(b.rewards, b.values, b.ends, b.bootstrapValues, m_config.gamma, m_config.gaeLambda);
    RunningNormalizer local(m_normalizer.getSize(), m_config.observationClip);
    local.update(b.rawObservations);
    const int n = int(b.observations.rows()), k = int(b.actions.rows()), nm = n + m_criticSize;
    std::vector<double> out;
    out.reserve(std::size_t(steps) * (nm + k + 3) + 2 * nm + 8 +
                2 * b.episodeReturns.size());
    out.push_back(steps);
    auto append = [&out](const auto& m) {
      for (Eigen::Index i = 0; i < m.size(); ++i) out.push_back(double(m.data()[i]));
    };
    append(m_criticSize > 0 ? b.criticObservations : b.observations);
    append(b.actions);
    out.insert(out.end(), b.logProbs.begin(), b.logProbs.end());
    out.insert(out.end(), gae.advantages.begin(), gae.advantages.end());
    out.insert(out.end(), gae.returns.begin(), gae.returns.end());
    out.push_back(local.getCount());
    append(local.getMean());
    append(local.getSumSquaredDeviations());
    out.push_back(double(b.episodeReturns.size()));
    out.insert(out.end(), b.episodeReturns.begin(), b.episodeReturns.end());
    out.insert(out.end(), b.episodeLengths.begin(), b.episodeLengths.end());
    return out;
  }

  void update(const std::vector<std::vector<double>>& gathered, IterationLog& row) {
    const int n = m_policy.getObservationSize(), k = m_policy.getActionSize(), nm = n + m_criticSize;
    Eigen::Index total = 0;
    for (const auto& m : gathered) total += Eigen::Index(m.at(0));
    const RunningNormalizer normalizerOfRollout = policyNormalizer();  // what normalised this data
    PpoMinibatch<Scalar> data;
    data.observations.resize(n, total);
    if (m_criticSize > 0) data.criticObservations.resize(nm, total);
    data.actions.resize(k, total);
    data.logProbOld.resize(total);
    data.advantages.resize(total);
    data.returns.resize(total);
    double returnSum = 0, lengthSum = 0;
    std::int64_t episodes = 0;
    Eigen::Index col = 0;
    for (const auto& m : gathered) {
      const Eigen::Index T = Eigen::Index(m[0]);
      std::size_t p = 1;
      auto take = [&](auto& block) {
        for (Eigen::Index i = 0; i < block.size(); ++i) block.data()[i] = Scalar(m[p++]);
      };
      Matrix inputs(nm, T), act(k, T);
      Vector lp(T), adv(T), ret(T);
      take(inputs);
      take(act);
      take(lp);
      take(adv);
      take(ret);
      data.observations.middleCols(col, T) = inputs.topRows(n);
      if (m_criticSize > 0) data.criticObservations.middleCols(col, T) = inputs;
      data.actions.middleCols(col, T) = act;
      data.logProbOld.segment(col, T) = lp;
      data.advantages.segment(col, T) = adv;
      data.returns.segment(col, T) = ret;
      col += T;
      RunningNormalizer local(nm, m_config.observationClip);
      const double count = m[p++];
      Eigen::VectorXd mean(nm), m2(nm);
      for (int i = 0; i < nm; ++i) mean(i) = m[p++];
      for (int i = 0; i < nm; ++i) m2(i) = m[p++];
      local.setState(count, mean, m2);
      if (m_config.normalizeObservations) m_normalizer.merge(local);
      const std::size_t E = std::size_t(m[p++]);
      for (std::size_t e = 0; e < E; ++e) returnSum += m[p + e];
      for (std::size_t e = 0; e < E; ++e) lengthSum += m[p + E + e];
      episodes += std::int64_t(E);
    }
    if (m_config.mirrorAugmentation) appendMirrored(data, normalizerOfRollout);
    if (m_config.mirrorLossWeight > 0) {
      data.mirroredObservations = mirrorObservations(data.observations, normalizerOfRollout);
      data.actionMirror = m_actionMirror;
    }
    const PpoUpdateStats stats =
        runPpoUpdate(m_policy, m_value, m_adam, data, m_config, row.learningRate, m_updateRng);
    if (m_config.lrSchedule == LrSchedule::kAdaptiveKl) m_adaptiveRate = stats.learningRate;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    row.episodes = episodes;
    row.meanReturn = episodes ? returnSum / double(episodes) : nan;
    row.meanEpisodeLength = episodes ? lengthSum / double(episodes) : nan;
    row.policyLoss = stats.policyLoss;
    row.valueLoss = stats.valueLoss;
    row.entropy = stats.entropy;
    row.approxKl = stats.approxKl;
    row.clipFraction = stats.clipFraction;
    row.gradNorm = stats.gradNorm;
  }

  // The mirror image of each normalised observation, through the normaliser that normalised it.
  Matrix mirrorObservations(const Matrix& observations, const RunningNormalizer& normalizer) const {
    const Eigen::Index N = observations.cols();
    const int n = int(observations.rows());
    Matrix obs(n, N);
    for (Eigen::Index j = 0; j < N; ++j) {
      const Eigen::VectorXd o = observations.col(j).template cast<double>();
      const Eigen::VectorXd raw = m_config.normalizeObservations ? normalizer.denormalize(o) : o;
      const Eigen::VectorXd mirrored = m_options.mirrorObservation(raw);
      if (mirrored.size() != n)
        throw std::runtime_error(fmt::format("PpoTrainer: the observation mirror returned {} entries, expected {}",
                                             mirrored.size(), n));
      obs.col(j) = (m_config.normalizeObservations ? normalizer.normalize(mirrored) : mirrored).template cast<Scalar>();
    }
    return obs;
  }

  // The action mirror as a k x k matrix P (column i = mirror of the i-th unit vector), for the
  // symmetry loss, which needs it linear: checked on a fixed non-trivial vector, and P P = I.
  Matrix makeActionMirror(int k) const {
    Eigen::MatrixXd P(k, k);
    for (int i = 0; i < k; ++i) {
      const Eigen::VectorXd m = m_options.mirrorAction(Eigen::VectorXd::Unit(k, i));
      if (m.size() != k)
        throw std::runtime_error(fmt::format("PpoTrainer: the action mirror returned {} entries, expected {}", m.size(), k));
      P.col(i) = m;
    }
    Eigen::VectorXd v(k);
    for (int i = 0; i < k; ++i) v(i) = 0.37 * (i + 1) - 0.11 * i * i;
    if ((m_options.mirrorAction(v) - P * v).norm() > 1e-9 * (1 + v.norm()) ||
        (P * P - Eigen::MatrixXd::Identity(k, k)).norm() > 1e-9)
      throw std::runtime_error("PpoTrainer: [ppo] mirror_loss_weight > 0 needs a linear action mirror that is its own "
                               "inverse; this task's is not");
    return P.template cast<Scalar>();
  }

  // Doubles `data`: each sample's mirror image, observed through the normaliser that normalised
  // the rollout, with its log π_old under the current (not yet updated) policy.
  void appendMirrored(PpoMinibatch<Scalar>& data, const RunningNormalizer& normalizer) const {
    const Eigen::Index N = data.observations.cols();
    const int n = int(data.observations.rows()), k = int(data.actions.rows());
    const Matrix obs = mirrorObservations(data.observations, normalizer);
    Matrix act(k, N);
    for (Eigen::Index j = 0; j < N; ++j) {
      const Eigen::VectorXd a = m_options.mirrorAction(data.actions.col(j).template cast<double>());
      if (a.size() != k)
        throw std::runtime_error(fmt::format("PpoTrainer: the action mirror returned {} entries, expected {}", a.size(), k));
      act.col(j) = a.template cast<Scalar>();
    }
    const Vector logProb = m_policy.calcLogProbs(m_policy.calcMean(obs, nullptr), act);
    PpoMinibatch<Scalar> both;
    both.observations.resize(n, 2 * N);
    both.observations << data.observations, obs;
    both.actions.resize(k, 2 * N);
    both.actions << data.actions, act;
    both.logProbOld.resize(2 * N);
    both.logProbOld << data.logProbOld, logProb;
    both.advantages.resize(2 * N);
    both.advantages << data.advantages, data.advantages;
    both.returns.resize(2 * N);
    both.returns << data.returns, data.returns;
    data = std::move(both);
  }

  // φ, ψ, normaliser (count, mean, M2): what every rank needs for the next rollout.
  std::vector<double> packState() const {
    std::vector<double> s;
    auto append = [&s](const auto& v) {
      for (Eigen::Index i = 0; i < v.size(); ++i) s.push_back(double(v(i)));
    };
    append(m_policy.getParameters());
    append(m_value.getParameters());
    s.push_back(m_normalizer.getCount());
    append(m_normalizer.getMean());
    append(m_normalizer.getSumSquaredDeviations());
    return s;
  }

  void unpackState(const std::vector<double>& s) {
    const Eigen::Index nP = m_policy.getParameterCount(), nV = m_value.getParameterCount();
    const int n = m_normalizer.getSize();
    if (Eigen::Index(s.size()) != nP + nV + 1 + 2 * n)
      throw std::runtime_error("PpoTrainer: broadcast state has the wrong size");
    Eigen::Map<const Eigen::VectorXd> all(s.data(), Eigen::Index(s.size()));
    m_policy.setParameters(all.head(nP).cast<Scalar>());
    m_value.setParameters(all.segment(nP, nV).cast<Scalar>());
    m_normalizer.setState(all(nP + nV), all.segment(nP + nV + 1, n), all.tail(n));
  }

  void saveCheckpoint() {
    const auto rngStates = m_mpi.gatherToRoot(rngToString(m_rolloutRng));
    const auto envStates = m_mpi.gatherToRoot(m_env->getResumeState());
    onRoot([&] { writeCheckpointOnRoot(rngStates, envStates); });
  }

  void writeFigure() const {
    const std::string why = writeLearningCurveFigure(
        PpoTrainer::getLogPath(m_options.outputDir), m_options.outputDir / "learning_curve",
        m_options.title);
    if (!why.empty()) std::fprintf(stderr, "warning: no learning-curve figure: %s\n", why.c_str());
  }

  /// Collective: if `localError` is not empty on any rank, every rank throws; rank 0's message
  /// lists the errors of all ranks.
  void throwIfAnyRankFailed(const char* what, const std::string& localError) const {
    if (!m_mpi.anyRank(!localError.empty())) return;
    const std::vector<std::string> all = m_mpi.gatherToRoot(localError);
    std::string message = localError.empty() ? "failed on another rank (see rank 0)" : localError;
    if (m_mpi.isRoot()) {
      message.clear();
      for (const auto& e : all)
        if (!e.empty()) message += (message.empty() ? "" : "; ") + e;
    }
    throw std::runtime_error(fmt::format("PpoTrainer: {} failed: {}", what, message));
  }

  /// Runs `work` on rank 0 only. An exception there is rethrown on rank 0 and reported as a
  /// std::runtime_error on the other ranks, so that no rank waits forever in a collective.
  void onRoot(const std::function<void()>& work) const {
    std::string error;
    std::exception_ptr failure;
    if (m_mpi.isRoot()) {
      try {
        work();
      } catch (const std::exception& e) {
        failure = std::current_exception();
        error = e.what();
        if (error.empty()) error = "unknown error";
      }
    }
    if (m_mpi.getSize() > 1) m_mpi.broadcastFromRoot(error);
    if (failure) std::rethrow_exception(failure);
    if (!error.empty()) throw std::runtime_error("PpoTrainer: rank 0 failed: " + error);
  }

  void writeCheckpointOnRoot(const std::vector<std::string>& rngStates,
                             const std::vector<std::string>& envStates) const {
    TrainingCheckpoint c;
    c.precision = m_config.precision;
    c.observationSize = m_policy.getObservationSize();
    c.actionSize = m_policy.getActionSize();
    c.criticObservationSize = m_criticSize;
    c.policyHidden = m_config.policyHidden;
    c.valueHidden = m_config.valueHidden;
    c.rankCount = m_mpi.getSize();
    c.iteration = m_iteration;
    c.samplesDone = m_samplesDone;
    c.wallTime_s = m_wallTime_s;
    c.policyParameters = getPolicyParameters();
    c.valueParameters = getValueParameters();
    c.adamFirstMoment = m_adam.getFirstMoment().template cast<double>();
    c.adamSecondMoment = m_adam.getSecondMoment().template cast<double>();
    c.adamStepCount = m_adam.getStepCount();
    c.adaptiveLearningRate = m_adaptiveRate;
    c.normalizerCount = m_normalizer.getCount();
    c.normalizerMean = m_normalizer.getMean();
    c.normalizerM2 = m_normalizer.getSumSquaredDeviations();
    c.updateRngState = rngToString(m_updateRng);
    c.rolloutRngStates = rngStates;
    c.envStates = envStates;
    c.configToml = formatPpoConfig(m_config);
    writeCheckpoint(c, PpoTrainer::getCheckpointPath(m_options.outputDir));
  }

  /// [training] init_checkpoint: the weights and observation statistics of another run's
  /// checkpoint; everything else of this run starts fresh.
  void loadInitialWeights(const std::filesystem::path& path) {
    std::string bytes;
    const std::string file = path.string();
    onRoot([&] {
      if (!std::filesystem::exists(path))
        throw InputError(fmt::format("[training] init_checkpoint = '{}': no such file (expected another run's "
                                     "checkpoint.bin)", file));
      bytes = readWholeFile(path);
    });
    m_mpi.broadcastFromRoot(bytes);
    TrainingCheckpoint c;
    try {
      c = decodeCheckpoint(std::move(bytes), file);
    } catch (const std::runtime_error& e) {
      throw InputError(fmt::format("[training] init_checkpoint: {}", e.what()));
    }
    const auto sizes = [](int n, int k, int m, const std::vector<int>& p, const std::vector<int>& v) {
      return fmt::format("{} inputs, {} actions, {} critic inputs, policy [{}], value [{}]", n, k, m, fmt::join(p, ", "),
                         fmt::join(v, ", "));
    };
    const std::string theirs = sizes(c.observationSize, c.actionSize, c.criticObservationSize, c.policyHidden, c.valueHidden);
    const std::string ours = sizes(m_policy.getObservationSize(), m_policy.getActionSize(), m_criticSize,
                                   m_config.policyHidden, m_config.valueHidden);
    if (theirs != ours)
      throw InputError(fmt::format("[training] init_checkpoint = '{}': its networks have {}, this run's {}", file, theirs,
                                   ours));
    m_policy.setParameters(c.policyParameters.cast<Scalar>());
    m_value.setParameters(c.valueParameters.cast<Scalar>());
    m_normalizer.setState(c.normalizerCount, c.normalizerMean, c.normalizerM2);
  }

  void loadCheckpoint(const std::filesystem::path& path) {
    // Rank 0 reads the file and broadcasts its bytes: no shared file system needed.
    std::string bytes;
    onRoot([&] { bytes = readWholeFile(path); });
    m_mpi.broadcastFromRoot(bytes);
    const std::string file = path.string();
    const TrainingCheckpoint c = decodeCheckpoint(std::move(bytes), file);
    // A checkpoint that does not fit the run is the user's input (another config or rank count),
    // not an internal failure: InputError, which the program reports as bad input (exit 2).
    auto mismatch = [&](const char* field, const std::string& found, const std::string& expected) {
      return InputError(fmt::format(
          "checkpoint '{}': field '{}': {} does not match this run's {}; resume with the same "
          "network, environment and MPI rank count",
          file, field, found, expected));
    };
    if (c.precision != m_config.precision)
      throw mismatch("precision", std::to_string(int(c.precision)),
                     std::to_string(int(m_config.precision)));
    if (c.observationSize != m_policy.getObservationSize() ||
        c.actionSize != m_policy.getActionSize())
      throw mismatch("observation_size",
                     fmt::format("{}/{}", c.observationSize, c.actionSize),
                     fmt::format("{}/{}", m_policy.getObservationSize(), m_policy.getActionSize()));
    if (c.criticObservationSize != m_criticSize)
      throw mismatch("critic_observation_size", std::to_string(c.criticObservationSize),
                     fmt::format("{} ([ppo] asymmetric_critic = {})", m_criticSize, m_config.asymmetricCritic));
    if (c.policyHidden != m_config.policyHidden)
      throw mismatch("policy_hidden", fmt::format("[{}]", fmt::join(c.policyHidden, ", ")),
                     fmt::format("[network] policy_hidden = [{}]", fmt::join(m_config.policyHidden, ", ")));
    if (c.valueHidden != m_config.valueHidden)
      throw mismatch("value_hidden", fmt::format("[{}]", fmt::join(c.valueHidden, ", ")),
                     fmt::format("[network] value_hidden = [{}]", fmt::join(m_config.valueHidden, ", ")));
    if (c.rankCount != m_mpi.getSize())
      throw mismatch("rank_count", std::to_string(c.rankCount) + " ranks",
                     std::to_string(m_mpi.getSize()) + " ranks");
    m_policy.setParameters(c.policyParameters.cast<Scalar>());
    m_value.setParameters(c.valueParameters.cast<Scalar>());
    m_adam.setState(c.adamFirstMoment.cast<Scalar>(), c.adamSecondMoment.cast<Scalar>(),
                    c.adamStepCount);
    m_normalizer.setState(c.normalizerCount, c.normalizerMean, c.normalizerM2);
    rngFromString(m_updateRng, c.updateRngState, "rng.update", file);
    rngFromString(m_rolloutRng, c.rolloutRngStates.at(std::size_t(m_mpi.getRank())),
                  "rng.rollout." + std::to_string(m_mpi.getRank()), file);
    // Every rank rebuilds its env's state; a failure on any stops all (no rank left in a collective).
    std::string envError;
    try {
      m_env->setResumeState(c.envStates.at(std::size_t(m_mpi.getRank())));
    } catch (const std::runtime_error& e) {
      envError = fmt::format("checkpoint '{}': field 'env.rank.{}': {}", file, m_mpi.getRank(), e.what());
    }
    if (m_mpi.anyRank(!envError.empty()))
      throw InputError(envError.empty() ? "another rank could not restore its env from the checkpoint (see rank 0)"
                                        : envError);
    m_iteration = c.iteration;
    m_samplesDone = c.samplesDone;
    m_wallTime_s = c.wallTime_s;
    m_adaptiveRate = c.adaptiveLearningRate;
  }

  PpoConfig m_config;
  TrainerOptions m_options;
  const MpiContext& m_mpi;
  std::unique_ptr<Environment> m_env;
  std::unique_ptr<RolloutWorker<Scalar>> m_worker;
  GaussianPolicy<Scalar> m_policy;
  ValueNetwork<Scalar> m_value;
  Adam<Scalar> m_adam;
  /// Over [o; c]: n + m components with m privileged critic inputs (the policy's are the first n).
  RunningNormalizer m_normalizer;
  int m_criticSize = 0;  ///< m: 0 unless [ppo] asymmetric_critic
  Matrix m_actionMirror;  // P for [ppo] mirror_loss_weight > 0 (makeActionMirror)
  std::mt19937_64 m_rolloutRng, m_updateRng;
  std::int64_t m_iteration = 0, m_samplesDone = 0;
  double m_wallTime_s = 0;
  double m_adaptiveRate = std::numeric_limits<double>::quiet_NaN();  // root only: lr_schedule "adaptive_kl"
  std::unique_ptr<TrainingLog> m_log;
};

}  // namespace

PpoTrainer::PpoTrainer(EnvironmentFactory factory, PpoConfig config, TrainerOptions options) {
  if (config.precision == Precision::kFloat)
    m_impl = std::make_unique<TrainerImpl<float>>(std::move(factory), std::move(config),
                                                  std::move(options));
  else
    m_impl = std::make_unique<TrainerImpl<double>>(std::move(factory), std::move(config),
                                                   std::move(options));
}
PpoTrainer::~PpoTrainer() = default;
TrainingSummary PpoTrainer::run() { return m_impl->run(); }
Eigen::VectorXd PpoTrainer::getPolicyParameters() const { return m_impl->getPolicyParameters(); }
Eigen::VectorXd PpoTrainer::getValueParameters() const { return m_impl->getValueParameters(); }
const RunningNormalizer& PpoTrainer::getNormalizer() const { return m_impl->getNormalizer(); }
std::int64_t PpoTrainer::getIteration() const { return m_impl->getIteration(); }

std::filesystem::path PpoTrainer::getKeptPolicyPath(const std::filesystem::path& outputDir, std::int64_t iteration) {
  return outputDir / "policies" / fmt::format("iteration-{:06d}.exgp", iteration);
}

}  // namespace exoguard::learning
