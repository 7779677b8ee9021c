// Multifield classification at build time (seed 004): the fields a scene's classifiers read,
// made when first used and only then. A [[field]] nobody names is never loaded; an
// intermediate (a field only another field is derived from) is freed once that one is made.
#pragma once

#include <functional>
#include <vector>

#include "voxray/scene/render_scene.h"

namespace voxray {

// Makes the fields scene.volumes' classifiers name (desc.volumes[i].opacity_field /
// material_field), through `cache`, into scene.fields, and points each VolumeObject at them.
// `load` reads a loaded field's source (file, phantom, voxelize) like a [[volume]].
// `drawn_key`: the cache key of the drawn volume's data (empty: fields derived from it are
// not cached). Records FieldStats and the bytes held. Throws for a mode that cannot read fields.
void build_fields(const SceneDesc& desc, RenderScene& scene, FieldCache& cache, const std::string& drawn_key,
                  const std::function<Volume(const VolumeDesc&)>& load);

// Per macrocell of obj (whose opacity field is `f`): can the classifier give any opacity over
// the field's values in the cell's world box? Conservative: the box is widened by the
// reconstruction's support, and a box reaching outside the field's grid includes `outside`.
std::vector<uint8_t> field_occupancy(const VolumeObject& obj, const SceneField& f, const OpacityClassifier& opacity);
// The value range [lo, hi] of field f over each macrocell of obj, as field_occupancy bounds it
// (lo > hi: the cell sees no value); the path tracer's majorants are built from it.
std::vector<Vec2f> field_cell_ranges(const VolumeObject& obj, const SceneField& f);

}  // namespace voxray
