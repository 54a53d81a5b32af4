#include "validation/csv_table.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "validation/errors.h"

namespace exoguard::validation {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path, NonFinite non_finite) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the file (does it exist?)", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path.string(), non_finite);
}

CsvTable CsvTable::parse(const std::string& text_in, const std::string& source, NonFinite non_finite) {
  CsvTable t;
  t.m_source = source;
  std::string text = text_in;
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 BOM
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string tl = trim(line);
    if (!have_header) {
      if (tl.empty()) continue;
      if (tl[0] == '#') {
        const std::string body = trim(tl.substr(1));
        const auto eq = body.find('=');
        if (eq != std::string::npos) t.m_meta[trim(body.substr(0, eq))] = trim(body.substr(eq + 1));
        continue;
      }
      t.m_names = splitFields(tl);
      for (std::size_t j = 0; j < t.m_names.size(); ++j) {
        const auto& n = t.m_names[j];
        if (n.empty())
          throw InputError(fmt::format("{}: line {}: header column {} has no name", source, line_no, j + 1));
        if (!t.m_index.emplace(n, j).second)
          throw InputError(fmt::format("{}: line {}: column name '{}' appears twice", source, line_no, n));
      }
      t.m_columns.assign(t.m_names.size(), {});
      have_header = true;
      continue;
    }
    if (tl.empty()) continue;
    if (tl[0] == '#') continue;
    const auto fields = splitFields(tl);
    if (fields.size() != t.m_names.size())
      throw InputError(fmt::format("{}: line {}: {} fields, but the header has {} columns", source, line_no,
                                   fields.size(), t.m_names.size()));
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const std::string& f = fields[j];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (f.empty() || end != f.c_str() + f.size() || errno == ERANGE)
        throw InputError(fmt::format("{}: line {}: column '{}': '{}' is not a number", source, line_no,
                                     t.m_names[j], f));
      if (!std::isfinite(v) && non_finite == NonFinite::Reject)
        throw InputError(fmt::format("{}: line {}: column '{}': value '{}' is not finite", source, line_no,
                                     t.m_names[j], f));
      t.m_columns[j].push_back(v);
    }
    ++t.m_num_rows;
    t.m_row_lines.push_back(line_no);
  }
  if (!have_header) throw InputError(fmt::format("{}: no header row (the file is empty)", source));
  return t;
}

const std::vector<double>& CsvTable::getColumn(const std::string& name) const {
  const auto it = m_index.find(name);
  if (it == m_index.end()) {
    std::string all;
    for (const auto& n : m_names) all += (all.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("{}: no column '{}' (columns are: {})", m_source, name, all));
  }
  return m_columns[it->second];
}

void writeCsv(const std::filesystem::path& path, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& columns,
              const std::vector<std::pair<std::string, std::string>>& metadata) {
  EXOGUARD_VALIDATION_DEMAND(names.size() == columns.size());
  const std::size_t n = columns.empty() ? 0 : columns.front().size();
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j].size() != n)
      throw InputError(fmt::format("{}: column '{}' has {} rows, the first column has {}", path.string(),
                                   names[j], columns[j].size(), n));
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(fmt::format("{}: cannot write the file", path.string()));
  for (const auto& [k, v] : metadata) out << "# " << k << " = " << v << '\n';
  for (std::size_t j = 0; j < names.size(); ++j) out << (j ? "," : "") << names[j];
  out << '\n';
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      const double v = columns[j][i];
      out << (j ? "," : "");
      if (std::isnan(v))
        out << "nan";
      else
        out << fmt::format("{:.10g}", v);
    }
    out << '\n';
  }
  if (!out) throw InputError(fmt::format("{}: error while writing", path.string()));
}

}  // namespace exoguard::validation
