#include "voxray/scene/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace voxray::scene {

SourceLoc loc_of(const toml::node& node, const std::string& file) {
    const auto& src = node.source();
    // Values from --set were parsed on their own and carry that as their path.
    std::string where = src.path && !src.path->empty() ? *src.path : file;
    return SourceLoc{where, int(src.begin.line), int(src.begin.column)};
}

const char* toml_type_name(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "a boolean";
        default: return "a date/time";
    }
}

TableReader::TableReader(const toml::table& table, std::string file, std::string where,
                         std::vector<std::string> known)
    : m_table(table), m_file(std::move(file)), m_where(std::move(where)), m_known(std::move(known)) {}

SourceLoc TableReader::loc(const char* key) const {
    if (const toml::node* n = m_table.get(key)) return loc_of(*n, m_file);
    return loc_of(m_table, m_file);
}

const toml::node* TableReader::get(const char* key) {
    return m_table.get(key);
}

void TableReader::fail(const char* key, const std::string& message) const {
    throw Error(loc(key), m_where + " " + key + ": " + message);
}

void TableReader::type_error(const char* key, const toml::node& node, const char* expected) const {
    throw Error(loc_of(node, m_file), m_where + " " + key + ": expected " + expected + ", got " + toml_type_name(node));
}

std::optional<double> TableReader::number(const char* key, double lo, double hi) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    double v;
    if (auto f = n->value_exact<double>()) v = *f;
    else if (auto i = n->value_exact<int64_t>()) v = double(*i);
    else type_error(key, *n, "a number");
    if (!std::isfinite(v) || v < lo || v > hi) {
        std::ostringstream s;
        s << "must be in [" << lo << ", " << hi << "], got " << v;
        if (lo == 0.0 && hi >= 1e300) s.str("must not be negative, got " + std::to_string(v));
        throw Error(loc_of(*n, m_file), m_where + " " + key + ": " + s.str());
    }
    return v;
}

std::optional<long long> TableReader::integer(const char* key, long long lo, long long hi) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    auto i = n->value_exact<int64_t>();
    if (!i) type_error(key, *n, "an integer");
    if (*i < lo || *i > hi)
        throw Error(loc_of(*n, m_file), m_where + " " + key + ": must be in [" + std::to_string(lo) + ", " +
                                            std::to_string(hi) + "], got " + std::to_string(*i));
    return *i;
}

std::optional<bool> TableReader::boolean(const char* key) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    auto b = n->value_exact<bool>();
    if (!b) type_error(key, *n, "true or false");
    return *b;
}

std::optional<std::string> TableReader::string(const char* key) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    auto s = n->value_exact<std::string>();
    if (!s) type_error(key, *n, "a string");
    return *s;
}

std::optional<std::string> TableReader::choice(const char* key, const std::vector<std::string>& choices) {
    auto s = string(key);
    if (!s) return s;
    if (std::find(choices.begin(), choices.end(), *s) != choices.end()) return s;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
    std::string hint = did_you_mean(*s, choices);
    throw Error(loc(key), m_where + " " + key + ": unknown value \"" + *s + "\"; must be one of " + list +
                              (hint.empty() ? "" : " (" + hint + ")"));
}

std::optional<std::vector<double>> TableReader::numbers(const char* key, size_t min_count, size_t max_count) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) type_error(key, *n, "an array of numbers");
    if (a->size() < min_count || a->size() > max_count) {
        std::string want = min_count == max_count ? std::to_string(min_count)
                                                  : std::to_string(min_count) + " to " + std::to_string(max_count);
        throw Error(loc_of(*n, m_file), m_where + " " + key + ": expected " + want + " numbers, got " +
                                            std::to_string(a->size()));
    }
    std::vector<double> out;
    for (const toml::node& e : *a) {
        if (auto f = e.value_exact<double>()) out.push_back(*f);
        else if (auto i = e.value_exact<int64_t>()) out.push_back(double(*i));
        else throw Error(loc_of(e, m_file), m_where + " " + key + ": expected a number, got " + toml_type_name(e));
        if (!std::isfinite(out.back()))
            throw Error(loc_of(e, m_file), m_where + " " + key + ": numbers must be finite");
    }
    return out;
}

std::optional<Vec3d> TableReader::vec3(const char* key, bool allow_scalar) {
    const toml::node* n = m_table.get(key);
    if (n && allow_scalar && (n->is_integer() || n->is_floating_point())) {
        double v = *number(key);
        return Vec3d(v);
    }
    auto v = numbers(key, 3, 3);
    if (!v) return std::nullopt;
    return Vec3d((*v)[0], (*v)[1], (*v)[2]);
}

const toml::table* TableReader::subtable(const char* key) {
    const toml::node* n = get(key);
    if (!n) return nullptr;
    if (!n->is_table()) type_error(key, *n, "a table");
    return n->as_table();
}

const toml::array* TableReader::array(const char* key) {
    const toml::node* n = get(key);
    if (!n) return nullptr;
    if (!n->is_array()) type_error(key, *n, "an array");
    return n->as_array();
}

void TableReader::finish() const {
    for (auto&& [k, v] : m_table) {
        std::string key(k.str());
        if (std::find(m_known.begin(), m_known.end(), key) != m_known.end()) continue;
        std::string hint = did_you_mean(key, m_known);
        throw Error(SourceLoc{m_file, int(k.source().begin.line), int(k.source().begin.column)},
                    m_where + ": unknown key '" + key + "'" + (hint.empty() ? "" : "; " + hint));
    }
}

}  // namespace voxray::scene
