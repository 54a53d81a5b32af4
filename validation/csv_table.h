#pragma once
/// @file csv_table.h
/// Reading and writing the project's CSV tables: optional leading `# key = value` lines
/// (metadata), one header row of named columns, then numeric rows. Columns are found by name,
/// never by position.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace exoguard::validation {

/// Whether NaN/inf fields are accepted (some raw sources use NaN for "absent").
enum class NonFinite { Reject, Accept };

/// A numeric CSV table, column-major.
class CsvTable {
 public:
  /// Parses @p path. @throws InputError naming the file and line for a missing header, a duplicate
  /// or empty column name, a row with the wrong number of fields or a field that is not a number.
  static CsvTable read(const std::filesystem::path& path, NonFinite non_finite = NonFinite::Reject);

  /// Parses text already in memory; @p source names it in messages.
  static CsvTable parse(const std::string& text, const std::string& source,
                        NonFinite non_finite = NonFinite::Reject);

  bool hasColumn(const std::string& name) const { return m_index.count(name) != 0; }
  /// @throws InputError naming the file, the column and the columns there are.
  const std::vector<double>& getColumn(const std::string& name) const;
  const std::vector<std::string>& getColumnNames() const { return m_names; }
  std::size_t getNumRows() const { return m_num_rows; }
  /// The file's line number (from 1) of each data row, for messages about a row's values.
  const std::vector<int>& getRowLines() const { return m_row_lines; }
  /// `# key = value` lines before the header (trimmed).
  const std::map<std::string, std::string>& getMetadata() const { return m_meta; }
  const std::string& getSource() const { return m_source; }

 private:
  std::string m_source;
  std::vector<std::string> m_names;
  std::map<std::string, std::size_t> m_index;
  std::vector<std::vector<double>> m_columns;
  std::map<std::string, std::string> m_meta;
  std::size_t m_num_rows = 0;
  std::vector<int> m_row_lines;
};

/// Writes a CSV file with `# key = value` metadata lines (may be empty), a header and rows.
/// Numbers are written with 10 significant digits ("nan" for NaN). Creates parent folders.
/// @throws InputError if a column's length differs from the others or the file cannot be written.
void writeCsv(const std::filesystem::path& path, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& columns,
              const std::vector<std::pair<std::string, std::string>>& metadata = {});

}  // namespace exoguard::validation
