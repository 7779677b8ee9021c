// Segmentation of a volume into two-level objects (seed 001 §III): see the header.
#include "voxray/classify/object_map.h"

#include "voxray/volume/distance_transform.h"
#include "voxray/volume/volume.h"

namespace voxray {

size_t ObjectSet::size_bytes() const {
    size_t bytes = (ids.size() + cell_object.size()) * sizeof(uint16_t);
    std::vector<const std::vector<float>*> counted;
    for (const auto& d : distance)
        if (d && std::find(counted.begin(), counted.end(), d.get()) == counted.end()) {
            counted.push_back(d.get());
            bytes += d->size() * sizeof(float);
        }
    return bytes;
}

namespace {

// Object index (1-based) per label value, 0 for labels no object claims.
std::vector<uint16_t> label_lookup(const std::vector<ObjectDesc>& objects, const Volume& labels) {
    const size_t count = labels.type() == VoxelType::u8 ? 256 : 65536;
    std::vector<uint16_t> lookup(count, 0);
    for (size_t k = 0; k < objects.size(); ++k) {
        const ObjectDesc& o = objects[k];
        if (!o.label) throw Error(o.loc, "object '" + o.name + "': with a label volume every object needs label = N");
        if (*o.label < 0 || size_t(*o.label) >= count)
            throw Error(o.loc, "object '" + o.name + "': label " + std::to_string(*o.label) + " is outside the label volume's type " +
                                   voxel_type_name(labels.type()) + " (0.." + std::to_string(count - 1) + ")");
        if (lookup[size_t(*o.label)] != 0)
            throw Error(o.loc, "object '" + o.name + "': label " + std::to_string(*o.label) + " is already object '" +
                                   objects[lookup[size_t(*o.label)] - 1].name + "'");
        lookup[size_t(*o.label)] = uint16_t(k + 1);
    }
    return lookup;
}

}  // namespace

ObjectSet build_object_set(const Volume& data, const Volume* labels, std::vector<ObjectDesc> objects) {
    if (objects.size() > 65535) throw Error("two-level rendering: at most 65535 objects per volume");
    ObjectSet set;
    set.dims = data.dims();
    set.ids.assign(data.voxel_count(), 0);
    const GridGeometry& g = data.geometry();
    if (labels) {
        if (labels->type() != VoxelType::u8 && labels->type() != VoxelType::u16)
            throw Error(std::string("the label volume must hold integer labels of type u8 or u16, got ") + voxel_type_name(labels->type()));
        const std::vector<uint16_t> lookup = label_lookup(objects, *labels);
        const GridGeometry& lg = labels->geometry();
        const bool same_grid = lg.dims == g.dims && lg.spacing == g.spacing && lg.origin == g.origin && lg.direction == g.direction;
        for (int k = 0; k < g.dims.z; ++k)
            for (int j = 0; j < g.dims.y; ++j)
                for (int i = 0; i < g.dims.x; ++i) {
                    Vec3i l(i, j, k);
                    if (!same_grid) {
                        const Vec3d q = lg.index_from_world(g.world_from_index(Vec3d(i, j, k)));
                        l = Vec3i(int(std::lround(q.x)), int(std::lround(q.y)), int(std::lround(q.z)));
                        if (glm::any(glm::lessThan(l, Vec3i(0))) || glm::any(glm::greaterThanEqual(l, lg.dims))) continue;
                    }
                    const double v = labels->value(l.x, l.y, l.z);
                    set.ids[data.index(i, j, k)] = lookup[size_t(v)];
                }
    } else {
        for (const ObjectDesc& o : objects)
            if (!o.range) throw Error(o.loc, "object '" + o.name + "': without a label volume every object needs range = [lo, hi]");
        for (int k = 0; k < g.dims.z; ++k)
            for (int j = 0; j < g.dims.y; ++j)
                for (int i = 0; i < g.dims.x; ++i) {
                    const double f = data.value(i, j, k);
                    for (size_t o = 0; o < objects.size(); ++o)
                        if (f >= objects[o].range->first && f <= objects[o].range->second) {
                            set.ids[data.index(i, j, k)] = uint16_t(o + 1);
                            break;
                        }
                }
    }

    // Per object: its value range over its voxels (the default window and iso).
    std::vector<std::pair<float, float>> values(objects.size(), {kInfinity, -kInfinity});
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
                const uint16_t id = set.ids[data.index(i, j, k)];
                if (id == 0) continue;
                const float f = float(data.value(i, j, k));
                if (!std::isfinite(f)) continue;
                values[id - 1].first = std::min(values[id - 1].first, f);
                values[id - 1].second = std::max(values[id - 1].second, f);
            }
    set.distance.resize(objects.size());
    for (size_t o = 0; o < objects.size(); ++o) {
        const ObjectDesc& d = objects[o];
        auto [lo, hi] = values[o];
        if (!(lo <= hi)) lo = hi = 0.f;
        if (d.window) set.windows.push_back(*d.window);
        else if (d.mode == LocalMode::xray) {
            // The integral of the object's largest value along the grid's diagonal.
            const Vec3d diagonal = g.world_from_index(Vec3d(g.dims - 1)) - g.world_from_index(Vec3d(0.0));
            set.windows.push_back({0.f, std::max(hi * float(glm::length(diagonal)), 1e-6f)});
        } else set.windows.push_back({lo, hi > lo ? hi : lo + 1.f});
        set.isos.push_back(d.iso ? *d.iso : 0.5f * (lo + hi));
        if (d.modulate.by != ModulateBy::distance) continue;
        size_t other = objects.size();
        for (size_t q = 0; q < objects.size(); ++q)
            if (objects[q].name == d.modulate.object) other = q;
        if (other == objects.size()) {
            std::vector<std::string> names;
            for (const ObjectDesc& q : objects) names.push_back(q.name);
            const std::string hint = did_you_mean(d.modulate.object, names);
            throw Error(d.modulate.loc, "object '" + d.name + "': modulate.object names no object: \"" + d.modulate.object + "\"" +
                                   (hint.empty() ? "" : " (" + hint + ")"));
        }
        for (size_t q = 0; q < o; ++q)  // two objects modulated by the same one share its field
            if (objects[q].modulate.by == ModulateBy::distance && objects[q].modulate.object == d.modulate.object)
                set.distance[o] = set.distance[q];
        if (set.distance[o]) continue;
        std::vector<uint8_t> mask(set.ids.size());
        for (size_t v = 0; v < mask.size(); ++v) mask[v] = set.ids[v] == other + 1;
        set.distance[o] = std::make_shared<const std::vector<float>>(euclidean_distance_transform(mask, g.dims, g.spacing));
    }
    set.objects = std::move(objects);
    return set;
}

}  // namespace voxray
