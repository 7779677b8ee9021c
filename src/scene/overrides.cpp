// --set key.path=value: edits the parsed TOML before it is validated, so an override is checked
// exactly like the file's own value (and its errors cite the --set argument).
#include "overrides.h"

#include <algorithm>
#include <cctype>

#include "voxray/core/error.h"

namespace voxray::scene {

namespace {

std::vector<std::string> split_path(const std::string& key) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : key) {
        if (c == '.' || c == '[' || c == ']') {
            if (!cur.empty()) parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) parts.push_back(cur);
    return parts;
}

bool is_index(const std::string& s) {
    return !s.empty() && s.size() < 6 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}


}  // namespace

void apply_override(toml::table& root, const std::string& assignment) {
    const SourceLoc where{"--set " + assignment};
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw Error(where, "expected key.path=value");
    const std::string key = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    std::vector<std::string> path = split_path(key);
    if (path.empty()) throw Error(where, "empty key");

    // The value as TOML if it is one ("1024", "[1, 2, 3]", "true", "\"x\""), else as a string,
    // so --set volume.file=head.nrrd needs no quotes. Either way it is parsed with the --set
    // argument as its source, which later errors cite.
    const std::string source = "--set " + assignment;
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value, std::string_view(source));
    } catch (const toml::parse_error&) {
        std::string quoted = "\"";
        for (char c : value) {
            if (c == '"' || c == '\\') quoted += '\\';
            quoted += c;
        }
        quoted += '"';
        try {
            parsed = toml::parse("v = " + quoted, std::string_view(source));
        } catch (const toml::parse_error& e) {
            throw Error(where, "cannot read the value: " + std::string(e.description()));
        }
    }
    toml::node* node_value = parsed.get("v");

    toml::node* cur = &root;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        const std::string& seg = path[i];
        if (toml::table* t = cur->as_table()) {
            if (!t->contains(seg)) t->insert(seg, toml::table{});
            cur = t->get(seg);
        } else if (toml::array* a = cur->as_array()) {
            size_t idx = 0;
            if (is_index(seg)) {
                idx = std::stoul(seg);
            } else if (a->size() == 1) {
                --i;  // "volume.step" with one volume means volume.0.step
            } else {
                throw Error(where, "'" + path[i - 1] + "' holds " + std::to_string(a->size()) +
                                       " entries; say which, e.g. " + path[i - 1] + ".0." + seg);
            }
            if (idx >= a->size())
                throw Error(where, "index " + std::to_string(idx) + " is out of range (" + std::to_string(a->size()) +
                                       " entries)");
            cur = a->get(idx);
        } else {
            throw Error(where, "'" + seg + "' is not a table");
        }
    }
    toml::table* target = cur->as_table();
    if (!target) {
        if (toml::array* a = cur->as_array(); a && a->size() == 1) target = a->get(0)->as_table();
    }
    if (!target) throw Error(where, "cannot set '" + path.back() + "' here");
    target->insert_or_assign(path.back(), std::move(*node_value));  // a move keeps the source region
}

}  // namespace voxray::scene
