// Each top-level table of a parsed scene as canonical TOML text (toml++'s formatter: keys in
// order, values normalised, comments and layout gone), so that two scenes that say the same
// compare equal however they are written. film.spp and [[post]] are left out: a render may be
// continued with more samples or another post step (SceneDesc::source_tables).
#include "source_tables.h"

#include <sstream>

namespace voxray::scene {

namespace {

std::string text_of(const toml::node& node) {
    std::ostringstream os;
    if (const toml::table* t = node.as_table()) os << toml::toml_formatter(*t);
    else if (const toml::array* a = node.as_array()) os << toml::toml_formatter(*a);
    else node.visit([&](const auto& v) { os << toml::toml_formatter(v); });
    return os.str();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> source_tables(const toml::table& root) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [key, node] : root) {
        const std::string name(key.str());
        if (name == "post") continue;
        if (name == "film" && node.is_table()) {
            toml::table film = *node.as_table();
            film.erase("spp");
            out.emplace_back("[film]", text_of(film));
        } else if (const toml::array* a = node.as_array(); a && a->is_array_of_tables()) {
            for (size_t i = 0; i < a->size(); ++i)
                out.emplace_back("[[" + name + "]] #" + std::to_string(i + 1), text_of(*a->get(i)));
        } else {
            out.emplace_back(node.is_table() ? "[" + name + "]" : name, text_of(node));
        }
    }
    return out;
}

}  // namespace voxray::scene
