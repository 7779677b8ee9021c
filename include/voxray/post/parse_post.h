// [[post]] tables -> PostStep. The `filter` key decides which other keys a table may hold, so a
// key of another filter is an unknown key with a did-you-mean (docs/scene-format.md, [[post]]).
// `voxray post` builds the same table from its options, so the CLI and the scene validate alike.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "voxray/post/post_step.h"

namespace voxray {

// The filter names, in the order the docs list them.
const std::vector<std::string>& post_filter_names();

// One table; `where` names it in messages, e.g. "[[post]] #2".
PostStep parse_post_step(const toml::table& table, const std::string& file, const std::string& where);

}  // namespace voxray
