// The scene's CSG tree ([csg.tree], docs/csg.md): one node table -> CsgNode. Every error names
// file:line:col of the offending value; unknown keys get a did-you-mean.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "voxray/csg/csg_tree.h"

namespace voxray {

// A node is `op = "union" | "intersection" | "difference"` with `children` (>= 2 tables),
// `primitive = "sphere" | "box" | "cylinder" | "cone" | "torus" | "half-space"` with that
// primitive's keys, or `mesh = "file"` (+ `units`); any node may add scale/rotate/translate or
// matrix. Mesh paths are resolved against `scene_dir` and appended to `mesh_files`; the leaf's
// CsgMeshRef::mesh is the index there.
CsgNode parse_csg_node(const toml::table& t, const std::string& file, const std::string& scene_dir,
                       std::vector<std::string>& mesh_files);

}  // namespace voxray
