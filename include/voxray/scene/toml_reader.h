// Checked access to one TOML table: every key read is marked used, wrong types and bad values
// are errors at the value's file:line:col, and finish() rejects the keys nobody read, with a
// did-you-mean (STYLE habit 5: unused parameters are errors).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray::scene {

SourceLoc loc_of(const toml::node& node, const std::string& file);

class TableReader {
public:
    // `where` names the table in messages, e.g. "[film]" or "[[volume]] #2"; `known` lists
    // every key the table may hold.
    TableReader(const toml::table& table, std::string file, std::string where, std::vector<std::string> known);

    const toml::table& table() const { return m_table; }
    const std::string& file() const { return m_file; }
    SourceLoc loc() const { return loc_of(m_table, m_file); }
    SourceLoc loc(const char* key) const;  // the value's location, or the table's
    bool has(const char* key) const { return m_table.contains(key); }

    std::optional<double> number(const char* key, double lo = -1e300, double hi = 1e300);
    std::optional<long long> integer(const char* key, long long lo, long long hi);
    std::optional<bool> boolean(const char* key);
    std::optional<std::string> string(const char* key);
    // One of `choices`, else an error listing them with a did-you-mean.
    std::optional<std::string> choice(const char* key, const std::vector<std::string>& choices);
    // An array of exactly N numbers (N = 3 for vectors); a single number is broadcast when
    // allow_scalar.
    std::optional<Vec3d> vec3(const char* key, bool allow_scalar = false);
    std::optional<std::vector<double>> numbers(const char* key, size_t min_count, size_t max_count);
    const toml::table* subtable(const char* key);
    const toml::array* array(const char* key);

    [[noreturn]] void fail(const char* key, const std::string& message) const;
    // Throws on the first key that is not a known one, with a did-you-mean.
    void finish() const;

private:
    const toml::node* get(const char* key);
    [[noreturn]] void type_error(const char* key, const toml::node& node, const char* expected) const;

    const toml::table& m_table;
    std::string m_file, m_where;
    std::vector<std::string> m_known;
};

const char* toml_type_name(const toml::node& node);

}  // namespace voxray::scene
