// Scene sections of the surfaces stage (src/scene/parse_surfaces.cpp).
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/scene_desc.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::scene {

// `file` relative to the scene file's folder (`scene_dir`, empty for the embedded scene).
std::string resolve_scene_path(const std::string& scene_dir, const std::string& file);

// The colour may be a reflectance spectrum (scene/parse_colour.h); it lands in color_spectrum.
SurfaceMaterial parse_surface_material(TableReader r, std::shared_ptr<const Spectrum>& color_spectrum);
MeshDesc parse_mesh(TableReader r, const std::string& scene_dir, int index);
CsgDesc parse_csg_solid(TableReader r, const std::string& scene_dir, int index);
ClipDesc parse_clip(TableReader r);

const std::vector<std::string>& surface_material_keys();
const std::vector<std::string>& mesh_keys();
const std::vector<std::string>& csg_keys();
const std::vector<std::string>& clip_keys();

}  // namespace voxray::scene
