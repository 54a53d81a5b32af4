// Strict reading of TOML tables: every key must be known, every value checked; errors name the
// file, line, key, the value received and what was expected (Drake-style strict parsing).
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace exoguard {

class StrictTable {
public:
    /// @param context  how the table is named in messages, e.g. "body 'thigh_l'".
    StrictTable(const toml::table& table, std::string file, std::string context);

    bool has(const std::string& key) const;
    std::string requireString(const std::string& key);
    std::string getString(const std::string& key, const std::string& fallback);
    double requireDouble(const std::string& key);
    double getDouble(const std::string& key, double fallback);
    /// A double inside [low, high]; otherwise an error naming the range and unit.
    double getDoubleIn(const std::string& key, double fallback, double low, double high,
                       const std::string& unit);
    double requireDoubleIn(const std::string& key, double low, double high, const std::string& unit);
    long long getInteger(const std::string& key, long long fallback, long long low, long long high);
    bool getBool(const std::string& key, bool fallback);
    std::array<double, 3> requireVec3(const std::string& key);
    std::array<double, 2> requireVec2(const std::string& key);
    std::vector<double> getDoubleArray(const std::string& key);
    std::vector<StrictTable> requireTableArray(const std::string& key);
    std::vector<StrictTable> getTableArray(const std::string& key);
    std::optional<StrictTable> getTable(const std::string& key);

    /// The table's keys, in the file's order (for tables keyed by names, e.g. coordinates).
    std::vector<std::string> keys() const;

    /// Marks `key` as read by another component's reader (a section of a shared file).
    void ignore(const std::string& key) { m_used.insert(key); }
    /// Throws InputError if any key was not read; with `known`, the message lists them as a hint.
    void finish(const std::vector<std::string>& known = {}) const;

    const std::string& file() const { return m_file; }
    const std::string& context() const { return m_context; }
    /// "file:line: context key" for messages.
    std::string where(const std::string& key) const;
    /// The node of `key` (marked read), or null when absent: for readers of their own value kinds.
    const toml::node* find(const std::string& key);

private:
    const toml::node& require(const std::string& key);
    const toml::table* m_table;
    std::string m_file;
    std::string m_context;
    std::set<std::string> m_used;
};

/// Parses a TOML file; a syntax error becomes an InputError naming the file and line.
toml::table parseTomlFile(const std::string& path);
/// Parses TOML text read from `source` (named in messages) as parseTomlFile does.
toml::table parseTomlText(const std::string& text, const std::string& source);

}  // namespace exoguard
