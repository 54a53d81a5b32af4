#include "validation/report.h"

#include <chrono>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>

#include "validation/csv_table.h"
#include "validation/errors.h"

#ifndef EXOGUARD_GNUPLOT
#define EXOGUARD_GNUPLOT "gnuplot"
#endif

namespace exoguard::validation {

std::filesystem::path shownPath(const ValidateOptions& o, const std::filesystem::path& path) {
  if (o.shown_dir.empty()) return path;
  const std::filesystem::path rel = path.lexically_relative(o.out_dir);
  return rel.empty() || rel == "." ? o.shown_dir : o.shown_dir / rel;
}


std::string escapeHtml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {

std::string shellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string gnuplotString(const std::string& s) {  // single-quoted gnuplot string
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

std::string fmtNumber(double v) {
  if (std::isnan(v)) return "NaN";
  return fmt::format("{:.10g}", v);
}

std::string fmtValue(double v) {
  if (std::isnan(v)) return "n/a";
  const double a = std::abs(v);
  if (a != 0 && (a < 1e-3 || a >= 1e5)) return fmt::format("{:.3e}", v);
  return fmt::format("{:.4g}", v);
}

const BaselineCheck* findBaseline(const ValidateOptions& o, const std::string& name) {
  return o.baseline ? o.baseline->find(name) : nullptr;
}

std::string baselineHeading(const Baseline& b) {
  return b.link.empty() ? escapeHtml(b.label)
                        : fmt::format("<a href=\"{}\">{}</a>", escapeHtml(b.link), escapeHtml(b.label));
}

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string writeDataBlock(const DataBlock& b) {
  std::string s = "$" + b.name + " << EOD\n# ";
  for (std::size_t j = 0; j < b.columns.size(); ++j) s += (j ? " " : "") + b.columns[j];
  s += "\n";
  const std::size_t n = b.values.empty() ? 0 : b.values.front().size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < b.values.size(); ++j) s += (j ? " " : "") + fmtNumber(b.values[j][i]);
    s += "\n";
  }
  return s + "EOD\n";
}

}  // namespace

std::string renderFigure(const Figure& f, const std::filesystem::path& dir, const std::string& gnuplot) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path gp = dir / (f.stem + ".gp");
  const std::filesystem::path png = dir / (f.stem + ".png");
  const std::filesystem::path svg = dir / (f.stem + ".svg");
  const std::filesystem::path log = dir / (f.stem + ".log");
  std::ostringstream s;
  s << "# " << f.title << "\n# Written by exoguard validate; run `gnuplot " << f.stem << ".gp` to redraw.\n";
  for (const auto& b : f.data) {
    const std::size_t n = b.values.empty() ? 0 : b.values.front().size();
    for (const auto& c : b.values) EXOGUARD_VALIDATION_DEMAND(c.size() == n);
    s << writeDataBlock(b);
  }
  const std::string common = "set title " + gnuplotString(f.title) + " noenhanced\nset key outside right top\n" +
                             "set grid\n" + f.gnuplot + "\n";
  // Outputs by name, and gnuplot run in the figure's folder: the script redraws where it lies, and
  // a report written into a temporary folder and moved into place keeps working scripts.
  s << "set terminal pngcairo size 960,600 font 'Sans,11'\nset output " << gnuplotString(png.filename().string()) << "\n"
    << common << "unset output\n";
  s << "set terminal svg size 960,600 dynamic font 'Sans,11'\nset output " << gnuplotString(svg.filename().string()) << "\n"
    << common << "unset output\n";
  {
    std::ofstream o(gp);
    if (!o) return "cannot write " + gp.string();
    o << s.str();
  }
  std::filesystem::remove(png);
  std::filesystem::remove(svg);
  const std::string exe = gnuplot.find('/') != std::string::npos ? std::filesystem::absolute(gnuplot).string() : gnuplot;
  const std::string cmd = "cd " + shellQuote(std::filesystem::absolute(dir).string()) + " && " + shellQuote(exe) + " " +
                          shellQuote(gp.filename().string()) + " > " + shellQuote(std::filesystem::absolute(log).string()) +
                          " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::string err;
  if (rc != 0 || !std::filesystem::exists(png) || !std::filesystem::exists(svg)) {
    std::ifstream l(log);
    std::stringstream ls;
    ls << l.rdbuf();
    err = fmt::format("gnuplot failed (exit {}) on {}: {}", rc, gp.string(), ls.str().substr(0, 600));
  } else {
    std::filesystem::remove(log);
  }
  return err;
}

int runValidation(const ValidateOptions& o, const std::vector<std::shared_ptr<const Suite>>& suites,
                  std::ostream& out, std::ostream& err) {
  try {
    std::set<std::string> names;
    for (const auto& s : suites) {
      EXOGUARD_VALIDATION_DEMAND(s != nullptr);
      EXOGUARD_VALIDATION_DEMAND(names.insert(s->getName()).second);
    }
    std::vector<std::shared_ptr<const Suite>> selected;
    if (o.suites.empty()) {
      selected = suites;
    } else {
      for (const auto& want : o.suites) {
        bool found = false;
        for (const auto& s : suites)
          if (s->getName() == want) { selected.push_back(s); found = true; }
        if (!found) {
          std::string all;
          for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
          throw InputError(fmt::format("--suite {}: no such suite (available: {})", want, all));
        }
      }
    }
    const Thresholds thresholds = Thresholds::load(o.thresholds_file);
    std::vector<std::pair<const Suite*, SuiteResult>> results;
    std::vector<double> suiteSeconds;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < selected.size(); ++k) {
      const auto& s = selected[k];
      if (o.progress) err << fmt::format("validate: suite {} of {}: {} ...", k + 1, selected.size(), s->getName()) << std::endl;
      const auto ts = std::chrono::steady_clock::now();
      results.emplace_back(s.get(), s->run(thresholds));
      const auto te = std::chrono::steady_clock::now();
      suiteSeconds.push_back(std::chrono::duration<double>(te - ts).count());
      if (o.progress)
        err << fmt::format("validate: suite {} of {}: {} done in {:.1f} s ({:.1f} s elapsed)", k + 1, selected.size(),
                           s->getName(), suiteSeconds.back(), std::chrono::duration<double>(te - t0).count())
            << std::endl;
    }

    std::filesystem::create_directories(o.out_dir);
    const std::filesystem::path fig_dir = o.out_dir / "figures";
    const std::string gnuplot = o.gnuplot.empty() ? std::string(EXOGUARD_GNUPLOT) : o.gnuplot;
    std::set<std::string> check_names, ids;
    int n_checks = 0, n_failed = 0;
    nlohmann::ordered_json jchecks = nlohmann::ordered_json::array(), jmetrics = nlohmann::ordered_json::array(),
                           jskipped = nlohmann::ordered_json::array();
    std::ostringstream body;
    std::ostringstream toc;
    std::set<std::string> warned;  // figure warnings already printed
    for (auto& [suite, r] : results) {
      for (const auto& t : r.tables) writeCsv(o.out_dir / t.relative_path, t.columns, t.values);
      for (auto& sec : r.sections) {
        EXOGUARD_VALIDATION_DEMAND(ids.insert(sec.id).second);
        int sec_failed = 0;
        for (const auto& c : sec.checks) {
          EXOGUARD_VALIDATION_DEMAND(check_names.insert(c.name).second);
          ++n_checks;
          if (!c.pass) { ++n_failed; ++sec_failed; }
          nlohmann::ordered_json j;
          j["name"] = c.name;
          j["value"] = numberOrNull(c.value);
          if (c.required) j["threshold"] = *c.required;
          else if (c.min && c.max) j["threshold"] = {*c.min, *c.max};
          else j["threshold"] = c.min ? *c.min : *c.max;
          j["comparison"] = c.getComparison();
          j["unit"] = c.unit;
          j["pass"] = c.pass;
          j["suite"] = suite->getName();
          j["threshold_name"] = c.threshold;
          j["description"] = c.description;
          if (const BaselineCheck* b = findBaseline(o, c.name))
            j["baseline"] = {{"value", numberOrNull(b->value)}, {"pass", b->pass}};
          jchecks.push_back(j);
        }
        for (const auto& m : sec.metrics)
          jmetrics.push_back({{"name", m.name}, {"value", numberOrNull(m.value)}, {"unit", m.unit},
                              {"suite", suite->getName()}, {"description", m.description}});
        for (const auto& s : sec.skipped) jskipped.push_back({{"suite", suite->getName()}, {"section", sec.id}, {"reason", s}});

        const char* badge = sec.checks.empty() ? "info" : sec_failed ? "fail" : "pass";
        toc << fmt::format("<li><a href=\"#{}\">{}</a> <span class=\"{}\">{}</span></li>\n", sec.id,
                           escapeHtml(sec.title), badge,
                           sec.checks.empty() ? "info" : sec_failed ? fmt::format("FAIL ({})", sec_failed) : "PASS");
        body << fmt::format("<section id=\"{}\">\n<h2>{} <span class=\"{}\">{}</span></h2>\n", sec.id,
                            escapeHtml(sec.title), badge, sec.checks.empty() ? "info" : sec_failed ? "FAIL" : "PASS");
        if (!sec.citation.empty())
          body << "<p class=\"cite\">Reference: " << escapeHtml(sec.citation) << "</p>\n";
        for (const auto& p : sec.paragraphs) body << "<p>" << escapeHtml(p) << "</p>\n";
        for (const auto& f : sec.figures) {
          std::string ferr = "figures disabled (--no-figures)";
          if (o.make_figures) ferr = renderFigure(f, fig_dir, gnuplot);
          body << "<figure>\n";
          if (ferr.empty())
            body << fmt::format("<a href=\"figures/{0}.png\"><img src=\"figures/{0}.svg\" alt=\"{1}\"></a>\n", f.stem,
                                escapeHtml(f.title));
          else {
            body << "<p class=\"fail\">Figure not drawn: " << escapeHtml(ferr) << "</p>\n";
            if (warned.insert(ferr).second) err << "warning: " << ferr << '\n';  // once per kind, not per figure
          }
          body << "<figcaption>" << escapeHtml(f.title) << ". " << escapeHtml(f.caption)
               << fmt::format(" [<a href=\"figures/{0}.png\">PNG</a>, <a href=\"figures/{0}.svg\">SVG</a>, "
                              "<a href=\"figures/{0}.gp\">gnuplot</a>]",
                              f.stem)
               << "</figcaption>\n</figure>\n";
        }
        if (!sec.checks.empty()) {
          // The baseline's column only where it has any of the section's checks (not in the experiments').
          const bool withBaseline = std::any_of(sec.checks.begin(), sec.checks.end(),
                                                [&](const Check& c) { return findBaseline(o, c.name) != nullptr; });
          body << "<table>\n<tr><th>check</th><th>value</th><th>threshold</th><th>unit</th><th>result</th>"
               << (withBaseline ? "<th>" + baselineHeading(*o.baseline) + "</th>" : std::string())
               << "<th>what and why</th></tr>\n";
          for (const auto& c : sec.checks) {
            std::string base;
            if (withBaseline) {
              const BaselineCheck* b = findBaseline(o, c.name);
              base = b ? fmt::format("<td class=\"{}\">{} {}</td>", b->pass ? "pass" : "fail", fmtValue(b->value),
                                     b->pass ? "PASS" : "FAIL")
                       : std::string("<td>-</td>");
            }
            body << fmt::format("<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td>"
                                "{}<td>{}<br><small>{}</small></td></tr>\n",
                                escapeHtml(c.name), fmtValue(c.value), escapeHtml(c.formatThreshold()),
                                escapeHtml(c.unit), c.pass ? "pass" : "fail", c.pass ? "PASS" : "FAIL", base,
                                escapeHtml(c.description), escapeHtml(c.reason));
          }
          body << "</table>\n";
        }
        if (!sec.metrics.empty()) {
          body << "<table class=\"metrics\">\n<tr><th>number</th><th>value</th><th>unit</th><th>meaning</th></tr>\n";
          for (const auto& m : sec.metrics)
            body << fmt::format("<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                                escapeHtml(m.name), fmtValue(m.value), escapeHtml(m.unit), escapeHtml(m.description));
          body << "</table>\n";
        }
        for (const auto& m : sec.motions) {
          if (!o.write_motion || m.files.empty()) continue;
          const std::filesystem::path dir = o.out_dir / m.folder;
          std::filesystem::create_directories(dir);
          if (!o.write_motion(dir, m)) continue;
          std::string list;
          for (const auto& f : m.files) list += (list.empty() ? "" : ",") + f.stem + ".js";
          body << fmt::format("<p>In 3-D: <a href=\"{}/viewer.html?motion={}\">watch it</a> &mdash; {}</p>\n",
                              escapeHtml(m.folder), escapeHtml(list), escapeHtml(m.caption));
        }
        for (const auto& s : sec.skipped) body << "<p class=\"skip\">Not evaluated: " << escapeHtml(s) << "</p>\n";
        body << "</section>\n";
      }
    }
    const bool passed = n_failed == 0;
    {
      nlohmann::ordered_json j;
      j["title"] = o.title;
      j["motion"] = o.motion;
      j["thresholds_file"] = o.thresholds_file.string();
      j["passed"] = passed;
      j["num_checks"] = n_checks;
      j["num_failed"] = n_failed;
      j["checks"] = jchecks;
      j["metrics"] = jmetrics;
      j["skipped"] = jskipped;
      if (o.baseline) j["baseline_label"] = o.baseline->label;
      std::ofstream f(o.out_dir / "metrics.json");
      if (!f) throw InputError(fmt::format("{}: cannot write metrics.json", o.out_dir.string()));
      f << j.dump(2) << '\n';
    }
    {
      std::ofstream f(o.out_dir / "index.html");
      if (!f) throw InputError(fmt::format("{}: cannot write index.html", o.out_dir.string()));
      f << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escapeHtml(o.title)
        << "</title>\n<style>\n"
           "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;"
           "vertical-align:top}\n.pass{color:#187a2f;font-weight:bold}.fail{color:#b3261e;font-weight:bold}"
           ".info{color:#555}.skip{color:#8a6d00}\n.cite{font-style:italic;color:#444}img{max-width:100%}"
           "figure{margin:1em 0}figcaption{font-size:90%;color:#444}\n</style>\n</head>\n<body>\n";
      f << "<h1>" << escapeHtml(o.title) << "</h1>\n";
      if (!o.motion.empty())
        f << "<p>Motion: " << escapeHtml(o.motion)
          << (o.motion_viewer.empty() ? std::string()
                                      : fmt::format(" &mdash; <a href=\"{}\">watch it in 3-D</a> (the person, the exo, "
                                                    "the ground forces and the pushes)", escapeHtml(o.motion_viewer)))
          << "</p>\n";
      f << fmt::format("<p>Result: <span class=\"{}\">{}</span> &mdash; {} of {} checks passed. Thresholds: "
                       "<code>{}</code>. Numbers: <a href=\"metrics.json\">metrics.json</a>.</p>\n",
                       passed ? "pass" : "fail", passed ? "PASS" : "FAIL", n_checks - n_failed, n_checks,
                       escapeHtml(o.thresholds_file.string()));
      f << "<ul>\n" << toc.str() << "</ul>\n";
      f << "<p>Time per suite (wall clock of this run):";
      for (std::size_t k = 0; k < results.size(); ++k)
        f << fmt::format("{} {} {:.1f} s", k ? "," : "", escapeHtml(results[k].first->getName()), suiteSeconds[k]);
      f << ".</p>\n" << body.str() << "</body>\n</html>\n";
    }
    // Summary table.
    std::size_t w = 5;
    for (const auto& j : jchecks) w = std::max(w, j["name"].get<std::string>().size());
    out << fmt::format("{:<{}}  {:>11}  {:>16}  {:<4}  {}", "check", w, "value", "threshold", "unit", "result");
    if (o.baseline) out << fmt::format("  {}", o.baseline->label);
    out << '\n';
    for (const auto& [suite, r] : results)
      for (const auto& sec : r.sections) {
        for (const auto& c : sec.checks) {
          out << fmt::format("{:<{}}  {:>11}  {:>16}  {:<4}  {}", c.name, w, fmtValue(c.value), c.formatThreshold(),
                             c.unit, c.pass ? "PASS" : "FAIL");
          if (o.baseline) {
            const BaselineCheck* b = findBaseline(o, c.name);
            out << (b ? fmt::format("    {:>11} {}", fmtValue(b->value), b->pass ? "PASS" : "FAIL") : std::string("    -"));
          }
          out << '\n';
        }
        for (const auto& s : sec.skipped) out << fmt::format("{:<{}}  SKIPPED: {}\n", sec.id, w, s);
      }
    out << fmt::format("{}: {} of {} checks passed; report {}\n", passed ? "PASS" : "FAIL", n_checks - n_failed,
                       n_checks, shownPath(o, o.out_dir / "index.html").string());
    return passed ? 0 : 1;
  } catch (const InputError& e) {
    err << "exoguard validate: error: " << e.what() << '\n';
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "exoguard validate: error: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace exoguard::validation
