#include "rl/training_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace exoguard::learning {

const char* TrainingLog::getHeader() {
  return "iteration,samples,mean_return,mean_episode_length,episodes,policy_loss,value_loss,"
         "entropy,approx_kl,clip_fraction,grad_norm,learning_rate,rollout_time_s,update_time_s,"
         "wall_time_s";
}

TrainingLog::TrainingLog(const std::filesystem::path& path, OpenMode mode,
                         std::int64_t keepThroughIteration)
    : m_path(path) {
  std::vector<std::string> kept;
  if (mode == OpenMode::kResume) {
    std::ifstream in(path);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
      if (first) {
        first = false;
        continue;  // header
      }
      if (line.empty()) continue;
      std::int64_t iteration = 0;
      try {
        iteration = std::stoll(line.substr(0, line.find(',')));
      } catch (const std::exception&) {
        continue;  // a row cut by a kill
      }
      if (iteration <= keepThroughIteration && line.find(',') != std::string::npos &&
          std::count(line.begin(), line.end(), ',') == 14)
        kept.push_back(line);
    }
  }
  m_out.open(path, std::ios::trunc);
  if (!m_out) throw std::runtime_error("TrainingLog: cannot open '" + path.string() + "'");
  m_out << getHeader() << '\n';
  for (const auto& line : kept) m_out << line << '\n';
  m_out.flush();
}

void TrainingLog::append(const IterationLog& r) {
  m_out << fmt::format("{},{},{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
                       "{:.10g},{:.6g},{:.6g},{:.6g}\n",
                       r.iteration, r.samples, r.meanReturn, r.meanEpisodeLength, r.episodes,
                       r.policyLoss, r.valueLoss, r.entropy, r.approxKl, r.clipFraction,
                       r.gradNorm, r.learningRate, r.rolloutTime_s, r.updateTime_s, r.wallTime_s);
  m_out.flush();
  if (!m_out) throw std::runtime_error("TrainingLog: cannot write '" + m_path.string() + "'");
}

std::string formatProgressLine(const IterationLog& r, std::int64_t totalIterations) {
  return fmt::format("iter {:>5}/{}  samples {:>9}  return {:>9.2f}  len {:>7.1f}  vloss {:>9.3g}  "
                     "kl {:.4f}  lr {:.2e}  {:.1f} s",
                     r.iteration, totalIterations, r.samples, r.meanReturn, r.meanEpisodeLength,
                     r.valueLoss, r.approxKl, r.learningRate, r.wallTime_s);
}

}  // namespace exoguard::learning
