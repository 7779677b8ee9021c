// Objects of two-level volume rendering (seed 001 §III): a segmentation of one volume into
// objects, each with its own local rendering mode and optical properties. The objects come from
// a label volume (u8/u16, registered to the data by world coordinates, nearest lookup) or, when
// none is given, from threshold segmentation of the data (value ranges -> objects). ObjectDesc
// is what [[volume.object]] says (src/scene/parse_objects.cpp); ObjectSet is what build_scene
// makes of it: one object index per data voxel (0 = no object, k = objects[k - 1]) and the
// distance fields the objects' modulations ask for -- nothing more.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "voxray/classify/linear_material.h"
#include "voxray/classify/opacity_classifier.h"
#include "voxray/core/error.h"
#include "voxray/core/math.h"

namespace voxray {

class Spectrum;
class Volume;

// The local rendering mode of one object (seed 001 §III-B).
enum class LocalMode { dvr, mip, isosurface, xray, contour };
const std::vector<std::string>& local_mode_names();  // "dvr", "mip", "isosurface", "xray", "contour"
LocalMode parse_local_mode(const std::string& name);  // one of local_mode_names()

// Per-sample opacity modulation (seed 001 §III-D) by x = the data value, the normalised
// gradient magnitude or the distance (mm) to another object: m = ramp over [lo, hi] (0 below,
// 1 above), or 1 - ramp with `invert` (e.g. near the other object opaque, far transparent).
enum class ModulateBy { none, value, gradient, distance };
struct ModulationDesc {
    ModulateBy by = ModulateBy::none;
    std::string object;  // distance: the other object's name
    float lo = 0.f, hi = 1.f;
    bool invert = false;
    SourceLoc loc;  // the modulate table, for messages
    float operator()(float x) const {
        const float r = std::clamp((x - lo) / (hi - lo), 0.f, 1.f);  // hi > lo (parsed so)
        return invert ? 1.f - r : r;
    }
};

// A per-object clipping plane: the side `normal` points to is cut away from this object; with
// `mode` the cut-away part is drawn in that mode instead of being hidden (seed 001 §III-D).
struct ObjectClip {
    Vec3f point{0.f};
    Vec3f normal{0.f, 0.f, 1.f};  // unit length
    std::optional<LocalMode> mode;
};

struct ObjectDesc {
    std::string name;
    SourceLoc loc;
    std::optional<int> label;                  // with a label volume
    std::optional<std::pair<float, float>> range;  // threshold segmentation: lo <= f <= hi
    LocalMode mode = LocalMode::dvr;
    float opacity = 1.f;                       // the object's weight in the global composite
    std::optional<OpacityClassifier> classifier;  // dvr: its own TF; absent: the volume's
    std::optional<LinearMaterial> material;       // dvr: its own material; absent: the volume's
    Vec3f color{1.f};                          // mip, xray, contour, isosurface
    std::shared_ptr<const Spectrum> color_spectrum;
    std::optional<float> iso;                  // isosurface; absent: the middle of the object's values
    std::optional<std::pair<float, float>> window;  // mip/xray grey window
    float sharpness = 4.f;                     // contour: exponent of (1 - |v.n|)
    ModulationDesc modulate;
    std::vector<ObjectClip> clips;
};

// What build_scene made of the objects of one volume.
struct ObjectSet {
    std::vector<ObjectDesc> objects;  // materials and colours in the film's space
    Vec3i dims{0};                    // the data volume's grid
    std::vector<uint16_t> ids;        // per data voxel: 0 or 1 + object index
    // Per object: the window its mip/xray grey uses and its iso value, resolved.
    std::vector<std::pair<float, float>> windows;
    std::vector<float> isos;
    // Per object: the Euclidean distance (mm) of each data voxel to the object its
    // modulation names, or empty when it modulates by something else.
    std::vector<std::shared_ptr<const std::vector<float>>> distance;
    // Per macrocell (filled by build_scene with the occupancy): the one object every voxel of
    // the cell belongs to, else 0. A two-level ray that skips such a cell keeps its segment open.
    std::vector<uint16_t> cell_object;
    size_t size_bytes() const;

    uint16_t id_at(const Vec3f& p) const {  // p in data index space, nearest voxel
        const int i = std::clamp(int(std::lround(p.x)), 0, dims.x - 1);
        const int j = std::clamp(int(std::lround(p.y)), 0, dims.y - 1);
        const int k = std::clamp(int(std::lround(p.z)), 0, dims.z - 1);
        return ids[(size_t(k) * size_t(dims.y) + size_t(j)) * size_t(dims.x) + size_t(i)];
    }
    float distance_at(size_t object, const Vec3f& p) const {
        const int i = std::clamp(int(std::lround(p.x)), 0, dims.x - 1);
        const int j = std::clamp(int(std::lround(p.y)), 0, dims.y - 1);
        const int k = std::clamp(int(std::lround(p.z)), 0, dims.z - 1);
        return (*distance[object])[(size_t(k) * size_t(dims.y) + size_t(j)) * size_t(dims.x) + size_t(i)];
    }
};

// Segments `data` into the objects: by `labels` (a u8/u16 volume on any grid, looked up at
// each data voxel's world position, nearest; outside its grid: no object) when given, else by
// each object's range (the first object whose range holds the value wins). Computes the
// distance fields the modulations need. Errors cite the object's scene location.
ObjectSet build_object_set(const Volume& data, const Volume* labels, std::vector<ObjectDesc> objects);

}  // namespace voxray
