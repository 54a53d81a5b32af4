#include "identification/tuning.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/input_error.h"
#include "config/strict_toml.h"
#include "identification/subject_scaling.h"

namespace exoguard::validation {

const std::vector<std::string>& getTuneMetricNames() {
  static const std::vector<std::string> names{"stride_duration", "stance_percent", "walking_speed"};
  return names;
}

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t dot = s.find('.', start);
    parts.push_back(s.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

/// Where a human.* path points; nullptr members when the path is unknown (message in `error`).
double* resolveHuman(model::HumanDescription& h, const std::string& path, std::string& error) {
  const auto p = split(path);
  if (p.size() >= 4 && p[1] == "body") {
    const int b = h.findBody(p[2]);
    if (b < 0) {
      error = fmt::format("no body '{}' in the human description {}", p[2], h.file);
      return nullptr;
    }
    auto& body = h.bodies[b];
    if (p.size() == 4 && p[3] == "mass_kg") return &body.mass;
    if (p.size() == 5 && p[3] == "com_m") {
      if (p[4] == "x") return &body.p_BCom[0];
      if (p[4] == "y") return &body.p_BCom[1];
      if (p[4] == "z") return &body.p_BCom[2];
    }
    error = "expected human.body.<body>.mass_kg or human.body.<body>.com_m.<x|y|z>";
    return nullptr;
  }
  if (p.size() == 4 && p[1] == "coordinate") {
    for (auto& body : h.bodies)
      for (auto& c : body.coordinates)
        if (c.name == p[2]) {
          if (p[3] == "damping_Nms_per_rad") return &c.damping;
          if (p[3] == "stiffness_Nm_per_rad") return &c.stiffness;
          error = "expected human.coordinate.<name>.damping_Nms_per_rad or .stiffness_Nm_per_rad";
          return nullptr;
        }
    error = fmt::format("no coordinate '{}' in the human description {}", p[2], h.file);
    return nullptr;
  }
  error = "expected human.body.<body>.mass_kg, human.body.<body>.com_m.<x|y|z>, "
          "human.coordinate.<name>.damping_Nms_per_rad or human.coordinate.<name>.stiffness_Nm_per_rad";
  return nullptr;
}

/// The same for model.* paths, by trying setModelParameter on a copy.
bool isModelPath(const std::string& path) { return path.rfind("model.", 0) == 0; }

}  // namespace

void setTuneParameter(TuneModel& m, const std::string& path, double value, const std::string& where) {
  if (!std::isfinite(value)) throw InputError(fmt::format("{}: {} = {}: expected a finite number", where, path, value));
  if (isModelPath(path)) {
    try {
      model::setModelParameter(m.config, path.substr(6), value);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: parameter '{}': {}", where, path, e.what()));
    }
    return;
  }
  if (path.rfind("human.", 0) == 0) {
    std::string error;
    double* ref = resolveHuman(m.human, path, error);
    if (!ref) throw InputError(fmt::format("{}: unknown parameter path '{}': {}", where, path, error));
    const bool mass = path.size() > 8 && path.compare(path.size() - 8, 8, ".mass_kg") == 0;
    const bool passive = path.find(".damping_") != std::string::npos || path.find(".stiffness_") != std::string::npos;
    if ((mass && !(value > 0)) || (passive && value < 0))
      throw InputError(fmt::format("{}: {} = {}: expected {}", where, path, value, mass ? "> 0 kg" : ">= 0"));
    *ref = value;
    return;
  }
  throw InputError(fmt::format("{}: unknown parameter path '{}': expected model.<path> (model_config.h) or human.<...>",
                               where, path));
}

TuneConfig readTuneConfig(const std::filesystem::path& path, const model::HumanDescription& human) {
  TuneConfig c;
  c.file = path.string();
  const toml::table root = parseTomlFile(c.file);
  StrictTable top(root, c.file, "");
  c.trial = top.getString("trial", c.trial);
  if (c.trial != "clip_inverse_dynamics" && c.trial != "clip_tracking")
    throw InputError(fmt::format("{} = '{}': expected clip_inverse_dynamics or clip_tracking", top.where("trial"), c.trial));
  c.duration = top.getDoubleIn("duration_s", c.duration, 1e-3, 60.0, "s");
  c.human_file = top.getString("human_file", "");
  c.failure_penalty = top.getDoubleIn("failure_penalty", c.failure_penalty, 0.0, 1e12, "");
  if (auto solver = top.getTable("solver")) {
    c.solver = parseOptimizerKind(solver->getString("kind", "ipopt"));
    c.options.tolerance = solver->getDoubleIn("tolerance", 1e-6, 1e-14, 1.0, "");
    c.options.max_iterations = static_cast<int>(solver->getInteger("max_iterations", 50, 1, 100000));
    c.options.seed = static_cast<int>(solver->getInteger("seed", 1, 1, 2000000000));
    c.options.population = static_cast<int>(solver->getInteger("population", 0, 0, 10000));
    c.options.initial_step_fraction = solver->getDoubleIn("initial_step_fraction", 0.3, 1e-6, 1.0, "");
    solver->finish();
  } else {
    c.options.tolerance = 1e-6;
    c.options.max_iterations = 50;
  }
  TuneModel probe{human, {}};
  for (auto& t : top.requireTableArray("parameter")) {
    TuneParameter p;
    p.path = t.requireString("path");
    p.lower = t.requireDouble("lower");
    p.upper = t.requireDouble("upper");
    p.start = t.requireDouble("start");
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower <= p.upper))
      throw InputError(fmt::format("{}: parameter '{}': bounds [{}, {}]: expected finite lower <= upper",
                                   t.where("lower"), p.path, p.lower, p.upper));
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw InputError(fmt::format("{}: parameter '{}': start = {}: expected inside [{}, {}]", t.where("start"), p.path,
                                   p.start, p.lower, p.upper));
    // The path and both bounds must be settable (unknown paths and out-of-range bounds fail here).
    for (double v : {p.start, p.lower, p.upper}) setTuneParameter(probe, p.path, v, t.where("path"));
    for (const auto& q : c.parameters)
      if (q.path == p.path) throw InputError(fmt::format("{}: parameter '{}' listed twice", t.where("path"), p.path));
    t.finish();
    c.parameters.push_back(p);
  }
  auto objective = top.getTable("objective");
  if (!objective) throw InputError(fmt::format("{}: missing [objective] (its [[objective.curve]] / [[objective.metric]] terms)", c.file));
  for (auto& t : objective->getTableArray("curve")) {
    TuneCurveTerm term;
    term.signal = t.requireString("signal");
    const auto& names = getCycleSignalNames();
    if (std::find(names.begin(), names.end(), term.signal) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError(fmt::format("{} = '{}': expected one of {}", t.where("signal"), term.signal, list));
    }
    const std::string side = t.getString("side", "right");
    if (side == "right") term.side = Side::Right;
    else if (side == "left") term.side = Side::Left;
    else throw InputError(fmt::format("{} = '{}': expected right or left", t.where("side"), side));
    term.weight = t.getDoubleIn("weight", 1.0, 0.0, 1e12, "");
    term.remove_offset = t.getBool("remove_offset", false);
    t.finish();
    c.curves.push_back(term);
  }
  for (auto& t : objective->getTableArray("metric")) {
    TuneMetricTerm term;
    term.name = t.requireString("name");
    const auto& names = getTuneMetricNames();
    if (std::find(names.begin(), names.end(), term.name) == names.end())
      throw InputError(fmt::format("{} = '{}': expected stride_duration, stance_percent or walking_speed",
                                   t.where("name"), term.name));
    term.target = t.requireDouble("target");
    term.weight = t.getDoubleIn("weight", 1.0, 0.0, 1e12, "");
    t.finish();
    c.metrics.push_back(term);
  }
  objective->finish();
  if (c.curves.empty() && c.metrics.empty())
    throw InputError(fmt::format("{}: [objective] has no [[objective.curve]] or [[objective.metric]] term", c.file));
  top.finish();
  return c;
}

TuneEvaluation evaluateTuneObjective(const TuneConfig& config, const GaitTrial& trial, const WinterReference& winter) {
  TuneEvaluation e;
  e.cycles = analyzeGaitCycles(trial);
  for (const auto& term : config.curves) {
    const LegCycles& leg = e.cycles.getLeg(term.side);
    const auto& ref = winter.getCurve(term.signal).mean;
    const std::string name = fmt::format("{}.{}", getSideName(term.side), term.signal);
    e.term_names.push_back(name);
    auto it = leg.curves.find(term.signal);
    if (leg.strides.empty() || it == leg.curves.end()) {
      e.term_values.push_back(config.failure_penalty);
      ++e.failed_terms;
      continue;
    }
    // Points 0..99 % (100 % is 0 % again), as gait_metrics.
    Eigen::VectorXd d = (it->second.mean - ref).head(kCyclePoints - 1);
    if (term.remove_offset) d.array() -= d.mean();
    e.term_values.push_back(term.weight * d.squaredNorm() / d.size());
  }
  for (const auto& term : config.metrics) {
    e.term_names.push_back(term.name);
    double value = std::numeric_limits<double>::quiet_NaN();
    if (term.name == "walking_speed") {
      const int n = trial.getNumSamples();
      if (n > 1 && trial.p_GPelvis.cols() == n)
        value = (trial.p_GPelvis(0, n - 1) - trial.p_GPelvis(0, 0)) / (trial.time(n - 1) - trial.time(0));
    } else {
      double sum = 0;
      int count = 0;
      for (const auto& leg : e.cycles.legs)
        for (const auto& s : leg.strides) {
          sum += term.name == "stride_duration" ? s.getDuration() : s.getStancePercent();
          ++count;
        }
      if (count > 0) value = sum / count;
    }
    if (!std::isfinite(value)) {
      e.term_values.push_back(config.failure_penalty);
      ++e.failed_terms;
    } else {
      e.term_values.push_back(term.weight * (value - term.target) * (value - term.target));
    }
  }
  for (double v : e.term_values) e.objective += v;
  return e;
}

namespace {
TuneModel modelAt(const TuneConfig& config, const TuneModel& base, const std::vector<double>& x) {
  TuneModel m = base;
  for (size_t i = 0; i < config.parameters.size(); ++i)
    setTuneParameter(m, config.parameters[i].path, x[i], config.file);
  return m;
}
}  // namespace

TuneResult runTuning(const TuneConfig& config, const TuneModel& base, const TrialBuilder& build,
                     const WinterReference& winter, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  TuneResult r;
  OptimizationProblem problem;
  problem.n = static_cast<int>(config.parameters.size());
  for (const auto& p : config.parameters) {
    problem.x0.push_back(p.start);
    problem.lower.push_back(p.lower);
    problem.upper.push_back(p.upper);
    problem.names.push_back(p.path);
  }
  r.start = problem.x0;
  int evaluations = 0;
  problem.objective = [&](const std::vector<double>& x) {
    ++evaluations;
    return evaluateTuneObjective(config, build(modelAt(config, base, x)), winter).objective;
  };
  r.before = evaluateTuneObjective(config, build(modelAt(config, base, r.start)), winter);
  out << fmt::format("tune: {} parameter(s), solver {}, objective at the start {:.6g}\n", problem.n,
                     getOptimizerKindName(config.solver), r.before.objective);
  for (size_t i = 0; i < r.before.term_names.size(); ++i)
    out << fmt::format("  {:<36} {:.6g}\n", r.before.term_names[i], r.before.term_values[i]);
  OptimizerOptions options = config.options;
  options.progress = [&](const OptimizationProgress& p) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out << fmt::format("  iteration {:>4}  evaluations {:>5}  objective {:.6g}  ({:.0f} s)\n", p.iteration,
                       p.evaluations, p.f, s);
    out.flush();
  };
  r.optimization = minimize(problem, config.solver, options);
  r.best = r.optimization.x;
  r.after = evaluateTuneObjective(config, build(modelAt(config, base, r.best)), winter);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out << fmt::format("tune: {} after {} iterations, {} evaluations, {:.0f} s: objective {:.6g} -> {:.6g}\n",
                     r.optimization.message, r.optimization.iterations, r.optimization.evaluations, r.wall_seconds,
                     r.before.objective, r.after.objective);
  for (size_t i = 0; i < config.parameters.size(); ++i)
    out << fmt::format("  {:<44} {:.6g} -> {:.6g}\n", config.parameters[i].path, r.start[i], r.best[i]);
  return r;
}

namespace {

class TuneSuite : public Suite {
 public:
  explicit TuneSuite(Section section) : m_section(std::move(section)) {}
  std::string getName() const override { return "tune"; }
  std::string getDescription() const override { return "exoguard tune: objective and curves before and after"; }
  SuiteResult run(const Thresholds&) const override { return {{m_section}, {}}; }

 private:
  Section m_section;
};

bool isAngle(const std::string& signal) { return signal.find("moment") == std::string::npos && signal.rfind("grf", 0) != 0; }

// model_tuned.toml: the tuned model as one --model-config file. Its model.* parameters by section
// (model.contact.stiffness -> [model.contact] stiffness), and the human file: human_tuned.toml
// beside it when human.* was tuned (a relative human_file is read against the file's directory),
// else the config's own, absolute.
void writeTunedModelConfig(const TuneConfig& config, const TuneResult& r, bool human_tuned,
                           const std::filesystem::path& path) {
  std::map<std::string, std::vector<std::pair<std::string, double>>> sections;
  for (size_t i = 0; i < config.parameters.size(); ++i) {
    const std::string& p = config.parameters[i].path;
    if (!isModelPath(p)) continue;
    const std::string rest = p.substr(6);  // "contact.stiffness"
    const auto dot = rest.find('.');
    sections[rest.substr(0, dot)].push_back({rest.substr(dot + 1), r.best[i]});
  }
  std::ofstream f(path);
  f << fmt::format("# exoguard tune --config {}: the tuned model, for --model-config (exoguard simulate, exoguard "
                   "model)\n# objective before {:.9g}, after {:.9g}; every parameter not named here is the model's "
                   "default\n[model]\n",
                   config.file, r.before.objective, r.after.objective);
  if (human_tuned)
    f << "human_file = \"human_tuned.toml\"\n";
  else if (!config.human_file.empty())
    f << "human_file = " << toml::value<std::string>(std::filesystem::absolute(config.human_file).lexically_normal().string())
      << "\n";  // toml++ quotes and escapes it
  for (const auto& [section, keys] : sections) {
    f << fmt::format("[model.{}]\n", section);
    for (const auto& [key, value] : keys) f << fmt::format("{} = {:.17g}\n", key, value);
  }
}
}  // namespace

int writeTuneOutputs(const TuneConfig& config, const TuneModel& base, const TuneResult& r,
                     const WinterReference& winter, const std::filesystem::path& dir, bool make_figures,
                     std::ostream& out, std::ostream& err) {
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "tuned_parameters.toml");
    f << fmt::format("# exoguard tune --config {}\n# solver {}: {} ({} iterations, {} evaluations)\n", config.file,
                     getOptimizerKindName(config.solver), r.optimization.message, r.optimization.iterations,
                     r.optimization.evaluations);
    f << fmt::format("# objective before {:.9g}, after {:.9g}\n[parameters]\n", r.before.objective, r.after.objective);
    for (size_t i = 0; i < config.parameters.size(); ++i)
      f << fmt::format("\"{}\" = {:.17g}  # start {:.17g}\n", config.parameters[i].path, r.best[i], r.start[i]);
  }
  bool anyHuman = false;
  for (const auto& p : config.parameters) anyHuman |= p.path.rfind("human.", 0) == 0;
  if (anyHuman) {
    TuneModel tuned = base;
    for (size_t i = 0; i < config.parameters.size(); ++i)
      setTuneParameter(tuned, config.parameters[i].path, r.best[i], config.file);
    tuned.human.name += "_tuned";
    writeHumanDescription(tuned.human, dir / "human_tuned.toml",
                          fmt::format("{} with the parameters of exoguard tune --config {}\n(see tuned_parameters.toml)",
                                      base.human.name, config.file));
  }
  writeTunedModelConfig(config, r, anyHuman, dir / "model_tuned.toml");
  nlohmann::json j;
  j["config"] = config.file;
  j["solver"] = getOptimizerKindName(config.solver);
  j["trial"] = config.trial;
  j["objective_before"] = r.before.objective;
  j["objective_after"] = r.after.objective;
  j["iterations"] = r.optimization.iterations;
  j["evaluations"] = r.optimization.evaluations;
  j["converged"] = r.optimization.converged;
  j["message"] = r.optimization.message;
  j["wall_seconds"] = r.wall_seconds;
  for (size_t i = 0; i < config.parameters.size(); ++i)
    j["parameters"].push_back({{"path", config.parameters[i].path}, {"lower", config.parameters[i].lower},
                               {"upper", config.parameters[i].upper}, {"start", r.start[i]}, {"best", r.best[i]}});
  for (size_t i = 0; i < r.before.term_names.size(); ++i)
    j["terms"].push_back({{"name", r.before.term_names[i]}, {"before", r.before.term_values[i]},
                          {"after", r.after.term_values[i]}});
  std::ofstream(dir / "tune_result.json") << j.dump(2) << "\n";

  Section sec;
  sec.id = "tune";
  sec.title = "Tuning: " + config.file;
  sec.citation = winter.citation;
  sec.paragraphs.push_back(fmt::format(
      "Solver {} ({}), trial {}: objective {:.6g} before, {:.6g} after ({} iterations, {} evaluations, {:.0f} s). {}",
      getOptimizerKindName(config.solver),
      config.solver == OptimizerKind::Ipopt ? "interior point, finite-difference gradients" : "CMA-ES, derivative-free",
      config.trial, r.before.objective, r.after.objective, r.optimization.iterations, r.optimization.evaluations,
      r.wall_seconds, r.optimization.message));
  for (size_t i = 0; i < config.parameters.size(); ++i)
    sec.metrics.push_back({"tune.parameter." + config.parameters[i].path, r.best[i], "",
                           fmt::format("tuned value (start {:.6g}, bounds [{:.6g}, {:.6g}])", r.start[i],
                                       config.parameters[i].lower, config.parameters[i].upper)});
  sec.metrics.push_back({"tune.objective.before", r.before.objective, "", "objective at the start values"});
  sec.metrics.push_back({"tune.objective.after", r.after.objective, "", "objective at the tuned values"});
  for (size_t i = 0; i < r.before.term_names.size(); ++i) {
    sec.metrics.push_back({"tune.term." + r.before.term_names[i] + ".before", r.before.term_values[i], "", "weighted term"});
    sec.metrics.push_back({"tune.term." + r.before.term_names[i] + ".after", r.after.term_values[i], "", "weighted term"});
  }
  for (const auto& term : config.curves) {
    const auto& ref = winter.getCurve(term.signal);
    const double k = isAngle(term.signal) ? 180.0 / M_PI : 1.0;
    Figure fig;
    fig.stem = fmt::format("tune_{}_{}", getSideName(term.side), term.signal);
    fig.title = fmt::format("{} {}: before and after tuning", getSideName(term.side), term.signal);
    fig.caption = fmt::format("Mean over strides of the trial before (start values) and after tuning, and Winter (1991){}.",
                              term.remove_offset ? "; the term compares shapes (offsets removed)" : "");
    DataBlock b;
    b.name = "c";
    b.columns = {"pct", "winter", "before", "after"};
    std::vector<double> pct, w, be, af;
    auto curveOf = [&](const TuneEvaluation& e) {
      const auto& leg = e.cycles.getLeg(term.side);
      auto it = leg.curves.find(term.signal);
      return it == leg.curves.end() ? Eigen::VectorXd::Constant(kCyclePoints, NAN) : it->second.mean;
    };
    const Eigen::VectorXd cb = curveOf(r.before), ca = curveOf(r.after);
    for (int i = 0; i < kCyclePoints; ++i) {
      pct.push_back(i);
      w.push_back(k * ref.mean(i));
      be.push_back(k * cb(i));
      af.push_back(k * ca(i));
    }
    b.values = {pct, w, be, af};
    fig.data.push_back(b);
    fig.gnuplot = fmt::format(
        "set xlabel '% of stride'\nset ylabel '{}'\nset key top right\n"
        "plot $c using 1:2 with lines lw 3 lc rgb '#888888' title 'Winter (1991)', "
        "$c using 1:3 with lines lw 2 dt 2 lc rgb '#cc3333' title 'before', "
        "$c using 1:4 with lines lw 2 lc rgb '#3355cc' title 'after'",
        isAngle(term.signal) ? "deg" : (term.signal.rfind("grf", 0) == 0 ? "N/kg" : "N m/kg"));
    sec.figures.push_back(fig);
  }
  ValidateOptions vo;
  vo.out_dir = dir;
  vo.title = "ExoGuard tuning";
  vo.motion = config.trial + " (" + config.file + ")";
  vo.make_figures = make_figures;
  return runValidation(vo, {std::make_shared<TuneSuite>(sec)}, out, err);
}

}  // namespace exoguard::validation
