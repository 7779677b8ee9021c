// The drawn volume as the renderer classifies it, as a volume of its own: what
// `voxray render --save-volume OUT.vdb` writes for Blender/Houdini (docs/openvdb.md).
#pragma once

#include <string>

#include "voxray/scene/render_scene.h"

namespace voxray {

// The extinction coefficient sigma_t (per mm) of every voxel of `obj`, f32 on its grid:
//   path mode (obj.medium built): the medium's sigma_t (its curve, or -ln(1 - alpha) / l),
//                                 times density_scale;
//   other modes:  -ln(1 - alpha) / l, with alpha the opacity classifier at the voxel's value and
//                 l = opacity_unit_distance -- the limit of the ray caster's opacity-corrected
//                 compositing as its step shrinks.
// A gradient-dependent classifier gets the central-difference |grad f| at the voxel, normalised
// as the renderer normalises it. Throws voxray::Error when obj is classified from another field.
Volume classified_extinction(const VolumeObject& obj);

// classified_extinction of scene.volumes[0] as an OpenVDB fog volume named "density" (world
// units = mm, values per mm). Throws voxray::Error when the scene draws no volume.
void save_classified_volume(const RenderScene& scene, const std::string& path);

}  // namespace voxray
