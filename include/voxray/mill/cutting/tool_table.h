// The tool table: [[tool]] tables in a scene file or in a small TOML file of their own.
//
//     [[tool]]
//     number = 1                 # the T word, 1..99999, unique
//     name = "6 mm ball"         # optional, default "T<number>"
//     type = "ball"              # "flat" | "ball" | "bull"
//     diameter = 6.0             # mm, > 0
//     corner_radius = 1.0        # bull only, in (0, diameter/2); flat is 0 and ball diameter/2
//     flute_length = 20.0        # > 0, at least the corner radius
//     shank_diameter = 6.0       # default: diameter
//     shank_length = 30.0        # > 0
//     holder_diameter = 40.0     # optional, together with holder_length
//     holder_length = 50.0
//
// Errors cite file:line:col (scene::TableReader): unknown keys with a did-you-mean, wrong types,
// missing keys, non-positive sizes, a corner radius out of range, duplicate numbers.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "voxray/mill/cutting/tool.h"

namespace voxray::mill {

struct ToolTable {
    std::vector<Tool> tools;  // in file order
    const Tool* find(int number) const;  // nullptr when absent
};

// Reads the "tool" array of `root` (a scene's top table or a tool file's); other keys are left
// to the caller. A root without "tool" gives an empty table.
ToolTable parse_tool_table(const toml::table& root, const std::string& file);

// A file holding only [[tool]] tables (at least one).
ToolTable read_tool_table_file(const std::string& path);

}  // namespace voxray::mill
