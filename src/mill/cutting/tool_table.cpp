#include "voxray/mill/cutting/tool_table.h"

#include <fstream>
#include <map>
#include <sstream>

#include "voxray/scene/toml_reader.h"

namespace voxray::mill {

using scene::TableReader;

const Tool* ToolTable::find(int number) const {
    for (const Tool& t : tools)
        if (t.number == number) return &t;
    return nullptr;
}

namespace {

const std::vector<std::string> kToolKeys = {"number",         "name",         "type",          "diameter",
                                            "corner_radius",  "flute_length", "shank_diameter", "shank_length",
                                            "holder_diameter", "holder_length"};

// Sizes: the reader checks "finite and >= 0"; zero is refused here with the value's location.
double positive(TableReader& r, const char* key, double v) {
    if (!(v > 0.0)) r.fail(key, "must be positive, got " + std::to_string(v));
    return v;
}

Tool parse_tool(TableReader r) {
    r.finish();  // first: a misspelt required key is reported as what it is, not as missing
    Tool t;
    t.loc = r.loc();
    auto number = r.integer("number", 1, 99999);
    if (!number) r.fail("number", "missing key 'number' (the T word)");
    t.number = int(*number);
    if (auto name = r.string("name")) t.name = *name;
    else t.name = std::string("T").append(std::to_string(t.number));  // not "T" + ...: GCC 12 warns falsely (-Wrestrict)
    auto type = r.choice("type", {"flat", "ball", "bull"});
    if (!type) r.fail("type", "missing key 'type' (\"flat\", \"ball\" or \"bull\")");
    t.type = *type == "flat" ? ToolType::flat : *type == "ball" ? ToolType::ball : ToolType::bull;
    auto need = [&](const char* key) {
        auto v = r.number(key, 0.0);
        if (!v) r.fail(key, std::string("missing key '") + key + "'");
        return positive(r, key, *v);
    };
    t.diameter = need("diameter");
    t.flute_length = need("flute_length");
    t.shank_length = need("shank_length");
    t.shank_diameter = r.has("shank_diameter") ? positive(r, "shank_diameter", *r.number("shank_diameter", 0.0)) : t.diameter;
    const double R = t.radius();
    auto corner = r.number("corner_radius", 0.0);
    switch (t.type) {
        case ToolType::flat:
            if (corner && *corner != 0.0) r.fail("corner_radius", "a flat end mill has corner radius 0; use type = \"bull\"");
            break;
        case ToolType::ball:
            if (corner && std::abs(*corner - R) > 1e-9 * R)
                r.fail("corner_radius", "a ball end mill's corner radius is diameter/2; leave it out");
            t.corner_radius = R;
            break;
        case ToolType::bull:
            if (!corner) r.fail("corner_radius", "missing key 'corner_radius' (a bull-nose mill needs one)");
            if (!(*corner > 0.0 && *corner < R)) {
                std::ostringstream s;
                s << "must be in (0, diameter/2) = (0, " << R << "), got " << *corner;
                r.fail("corner_radius", s.str());
            }
            t.corner_radius = *corner;
            break;
    }
    if (t.flute_length < t.corner_radius) {
        std::ostringstream s;
        s << t.flute_length << " is shorter than the corner radius " << t.corner_radius;
        r.fail("flute_length", s.str());
    }
    auto hd = r.number("holder_diameter", 0.0), hl = r.number("holder_length", 0.0);
    if (hd.has_value() != hl.has_value())
        r.fail(hd ? "holder_diameter" : "holder_length", "holder_diameter and holder_length come together");
    if (hd) {
        t.holder_diameter = positive(r, "holder_diameter", *hd);
        t.holder_length = positive(r, "holder_length", *hl);
    }
    validate_tool(t);  // the same rules as for tools made in code; cannot fail after the above
    return t;
}

}  // namespace

ToolTable parse_tool_table(const toml::table& root, const std::string& file) {
    ToolTable table;
    const toml::node* node = root.get("tool");
    if (!node) return table;
    const toml::array* tools = node->as_array();
    if (!tools) throw Error(scene::loc_of(*node, file), "tool: expected [[tool]] tables, got " + std::string(scene::toml_type_name(*node)));
    std::map<int, SourceLoc> seen;
    int i = 0;
    for (const toml::node& n : *tools) {
        ++i;
        const toml::table* t = n.as_table();
        if (!t) throw Error(scene::loc_of(n, file), "tool: expected [[tool]] tables, got " + std::string(scene::toml_type_name(n)));
        Tool tool = parse_tool(TableReader(*t, file, "[[tool]] #" + std::to_string(i), kToolKeys));
        auto [it, fresh] = seen.emplace(tool.number, tool.loc);
        if (!fresh)
            throw Error(tool.loc, "[[tool]] #" + std::to_string(i) + ": duplicate tool number " +
                                      std::to_string(tool.number) + " (first defined at " + it->second.str() + ")");
        table.tools.push_back(std::move(tool));
    }
    return table;
}

ToolTable read_tool_table_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path}, "cannot open the tool table");
    std::stringstream text;
    text << in.rdbuf();
    toml::table root;
    try {
        root = toml::parse(text.str(), std::string_view(path));
    } catch (const toml::parse_error& e) {
        const auto& src = e.source();
        throw Error(SourceLoc{path, int(src.begin.line), int(src.begin.column)}, std::string(e.description()));
    }
    TableReader top(root, path, "tool table", {"tool"});
    top.finish();
    ToolTable table = parse_tool_table(root, path);
    if (table.tools.empty()) throw Error(SourceLoc{path}, "tool table: no [[tool]] tables");
    return table;
}

}  // namespace voxray::mill
