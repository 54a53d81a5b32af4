#include "config/strict_toml.h"

#include <cmath>

#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard {

namespace {
std::string lineOf(const toml::node& node) {
    const auto& src = node.source();
    return src.begin.line ? std::to_string(src.begin.line) : std::string("?");
}
const char* typeName(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::array: return "an array";
        case toml::node_type::table: return "a table";
        default: return "a date/time";
    }
}
}  // namespace

StrictTable::StrictTable(const toml::table& table, std::string file, std::string context)
    : m_table(&table), m_file(std::move(file)), m_context(std::move(context)) {}

std::string StrictTable::where(const std::string& key) const {
    const toml::node* n = m_table->get(key);
    std::string line = n ? lineOf(*n) : lineOf(*m_table);
    std::string ctx = m_context.empty() ? key : m_context + " " + key;
    return fmt::format("{}:{}: {}", m_file, line, ctx);
}

bool StrictTable::has(const std::string& key) const { return m_table->contains(key); }

std::vector<std::string> StrictTable::keys() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : *m_table) out.emplace_back(k.str());
    return out;
}

const toml::node& StrictTable::require(const std::string& key) {
    const toml::node* n = m_table->get(key);
    if (!n) {
        throw InputError(fmt::format("{}:{}: {}: missing required field '{}'", m_file,
                                     lineOf(*m_table), m_context.empty() ? "table" : m_context, key));
    }
    m_used.insert(key);
    return *n;
}

std::string StrictTable::requireString(const std::string& key) {
    const toml::node& n = require(key);
    if (!n.is_string())
        throw InputError(fmt::format("{}: expected a string, got {}", where(key), typeName(n)));
    return *n.value<std::string>();
}

std::string StrictTable::getString(const std::string& key, const std::string& fallback) {
    return has(key) ? requireString(key) : fallback;
}

double StrictTable::requireDouble(const std::string& key) {
    const toml::node& n = require(key);
    if (!n.is_number())
        throw InputError(fmt::format("{}: expected a number, got {}", where(key), typeName(n)));
    const double v = *n.value<double>();
    // TOML allows nan and inf; no quantity of a config is one (a NaN mass passed every range check).
    if (!std::isfinite(v)) throw InputError(fmt::format("{} = {}: expected a finite number", where(key), v));
    return v;
}

double StrictTable::getDouble(const std::string& key, double fallback) {
    return has(key) ? requireDouble(key) : fallback;
}

double StrictTable::requireDoubleIn(const std::string& key, double low, double high,
                                    const std::string& unit) {
    double v = requireDouble(key);
    if (!(v >= low && v <= high)) {
        throw InputError(fmt::format("{} = {}: expected a value in [{}, {}] {}", where(key), v, low,
                                     high, unit));
    }
    return v;
}

double StrictTable::getDoubleIn(const std::string& key, double fallback, double low, double high,
                                const std::string& unit) {
    return has(key) ? requireDoubleIn(key, low, high, unit) : fallback;
}

long long StrictTable::getInteger(const std::string& key, long long fallback, long long low,
                                  long long high) {
    if (!has(key)) return fallback;
    const toml::node& n = require(key);
    if (!n.is_integer())
        throw InputError(fmt::format("{}: expected an integer, got {}", where(key), typeName(n)));
    long long v = *n.value<long long>();
    if (v < low || v > high)
        throw InputError(fmt::format("{} = {}: expected an integer in [{}, {}]", where(key), v, low, high));
    return v;
}

bool StrictTable::getBool(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const toml::node& n = require(key);
    if (!n.is_boolean())
        throw InputError(fmt::format("{}: expected true or false, got {}", where(key), typeName(n)));
    return *n.value<bool>();
}

std::vector<double> StrictTable::getDoubleArray(const std::string& key) {
    if (!has(key)) return {};
    const toml::node& n = require(key);
    const toml::array* arr = n.as_array();
    if (!arr) throw InputError(fmt::format("{}: expected an array of numbers, got {}", where(key), typeName(n)));
    std::vector<double> out;
    for (const auto& e : *arr) {
        if (!e.is_number())
            throw InputError(fmt::format("{}: expected an array of numbers, found {}", where(key), typeName(e)));
        const double v = *e.value<double>();
        if (!std::isfinite(v)) throw InputError(fmt::format("{}: {} in the array: expected finite numbers", where(key), v));
        out.push_back(v);
    }
    return out;
}

std::array<double, 3> StrictTable::requireVec3(const std::string& key) {
    require(key);
    auto v = getDoubleArray(key);
    if (v.size() != 3)
        throw InputError(fmt::format("{}: expected 3 numbers [x, y, z], got {}", where(key), v.size()));
    return {v[0], v[1], v[2]};
}

std::array<double, 2> StrictTable::requireVec2(const std::string& key) {
    require(key);
    auto v = getDoubleArray(key);
    if (v.size() != 2)
        throw InputError(fmt::format("{}: expected 2 numbers [low, high], got {}", where(key), v.size()));
    return {v[0], v[1]};
}

std::vector<StrictTable> StrictTable::requireTableArray(const std::string& key) {
    const toml::node& n = require(key);
    const toml::array* arr = n.as_array();
    if (!arr) throw InputError(fmt::format("{}: expected an array of tables, got {}", where(key), typeName(n)));
    std::vector<StrictTable> out;
    for (std::size_t i = 0; i < arr->size(); ++i) {
        const toml::table* t = (*arr)[i].as_table();
        if (!t) throw InputError(fmt::format("{}[{}]: expected a table", where(key), i));
        out.emplace_back(*t, m_file, fmt::format("{}[{}]", key, i));
    }
    return out;
}

std::vector<StrictTable> StrictTable::getTableArray(const std::string& key) {
    return has(key) ? requireTableArray(key) : std::vector<StrictTable>{};
}

std::optional<StrictTable> StrictTable::getTable(const std::string& key) {
    if (!has(key)) return std::nullopt;
    const toml::node& n = require(key);
    const toml::table* t = n.as_table();
    if (!t) throw InputError(fmt::format("{}: expected a table, got {}", where(key), typeName(n)));
    return StrictTable(*t, m_file, m_context.empty() ? key : m_context + "." + key);
}

const toml::node* StrictTable::find(const std::string& key) {
    const toml::node* n = m_table->get(key);
    if (n) m_used.insert(key);
    return n;
}

void StrictTable::finish(const std::vector<std::string>& known) const {
    for (const auto& [k, v] : *m_table) {
        std::string key(k.str());
        if (!m_used.count(key)) {
            std::string hint;
            for (const auto& n : known) hint += (hint.empty() ? "; known keys: " : ", ") + n;
            throw InputError(fmt::format("{}:{}: {}unknown key '{}'{}", m_file, lineOf(v),
                                         m_context.empty() ? "" : m_context + ": ", key, hint));
        }
    }
}

toml::table parseTomlFile(const std::string& path) {
    try {
        return toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        const auto& b = e.source().begin;
        if (b.line == 0) throw InputError(fmt::format("{}: cannot read: {}", path, e.description()));
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", path, b.line, b.column,
                                     e.description()));
    }
}

toml::table parseTomlText(const std::string& text, const std::string& source) {
    try {
        return toml::parse(text, source);
    } catch (const toml::parse_error& e) {
        const auto& b = e.source().begin;
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", source, b.line, b.column, e.description()));
    }
}

}  // namespace exoguard
