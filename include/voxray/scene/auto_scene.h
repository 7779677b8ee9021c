// The scene `voxray render FILE` makes when FILE is a volume or a mesh rather than a scene: the
// camera framing the data (the camera frames the scene's bounds when it is given no position),
// a headlight and an ambient light, and for a volume a transfer function from its histogram --
// the peaks `compare --iso auto` finds (iso_threshold.h):
//   three or more peaks (a CT: air, soft tissue, bone): a faint translucent layer from midway
//     air|soft to midway soft|dense, and an opaque shaded surface above midway soft|dense;
//   two peaks (a binary mask, a part, a signed distance): one opaque surface at ISO-50, on the
//     material's side -- below it when the grid's border (the outside) lies above it, as in a
//     signed distance that is negative inside;
//   fewer (a constant or one-material volume): the documented default ramp on the value range.
// The scene is TOML text with comments that say which peaks gave which value, so
// `voxray scene FILE -o scene.toml` hands the user a file to edit.
//
// Path traced (`--mode path`), the same classification becomes a scattering medium
// (docs/path-tracing.md): where the gradient is strong (the dense surface of a CT, a part's
// skin) it scatters like a surface, elsewhere like a fog; a key light from the camera's upper
// left casts shadows, an ambient sky fills them, and 64 samples per pixel converge it enough to
// judge the look.
#pragma once

#include <string>

#include "voxray/volume/volume.h"

namespace voxray {

enum class InputKind { scene, volume, mesh };

// Which integrator the automatic scene is written for.
enum class AutoRender { ray_cast, path };

// By the name: .stl .obj .ply .3mf (also .gz) are meshes; .nrrd .nhdr .mha .mhd .nii .nii.gz
// .tif .tiff volumes; .toml a scene. Anything else: a file whose content starts like TOML or a
// comment is a scene, else an Error that names what voxray reads.
InputKind input_kind(const std::string& path);

// `scene_dir`: the folder the scene will be read from (file paths in it are written relative to
// it); empty: the current folder.
std::string auto_volume_scene(const std::string& path, const Volume& volume, const std::string& scene_dir = "",
                              AutoRender how = AutoRender::ray_cast);
std::string auto_mesh_scene(const std::string& path, const std::string& scene_dir = "", AutoRender how = AutoRender::ray_cast);

}  // namespace voxray
