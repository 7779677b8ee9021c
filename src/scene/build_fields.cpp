// Multifield classification at build time: see build_fields.h.
#include "build_fields.h"

#include <cmath>
#include <map>

#include "voxray/volume/fields/derive_field.h"
#include "voxray/volume/filters/volume_filters.h"
#include "voxray/volume/gradient_statistics.h"
#include "voxray/volume/sampler.h"

namespace voxray {

namespace {

// Which modes read fields: the DVR marcher (dvr, and hybrid with surfaces), absorption and the
// path tracer's medium read both; the isosurface is found on the volume's own values, so it
// takes only its colour from a field.
const char* ray_mode_name(RayMode m) {
    static const char* const names[] = {"dvr", "mip", "minip", "sum", "average", "isosurface", "absorption",
                                        "adaptive_dvr", "adaptive_additive", "two_level", "path"};
    static_assert(sizeof names / sizeof names[0] == size_t(RayMode::path) + 1, "a name for every RayMode");
    return names[size_t(m)];
}

void check_mode(const SceneDesc& desc, const VolumeDesc& v) {
    const RayMode m = desc.render.mode;
    const bool reads_both = m == RayMode::dvr || m == RayMode::absorption || m == RayMode::path;
    if (!v.opacity_field.empty() && v.opacity_field != v.name && !reads_both)
        throw Error(v.opacity_field_loc, "[volume.opacity] field: opacity from another field is drawn by [render] mode = "
                                         "\"dvr\", \"absorption\" or \"path\", not \"" + std::string(ray_mode_name(m)) + "\"");
    if (!v.material_field.empty() && v.material_field != v.name && !reads_both && m != RayMode::isosurface)
        throw Error(v.material_field_loc, "[volume.material] field: colour from another field is drawn by [render] mode = "
                                          "\"dvr\", \"absorption\", \"isosurface\" or \"path\", not \"" + std::string(ray_mode_name(m)) + "\"");
}

std::string describe_params(DeriveOp op, const DeriveParams& p) {
    char buf[96];
    switch (op) {
    case DeriveOp::gaussian: std::snprintf(buf, sizeof buf, "(sigma %g)", p.sigma); return buf;
    case DeriveOp::median: std::snprintf(buf, sizeof buf, "(radius %d)", p.radius); return buf;
    case DeriveOp::distance: std::snprintf(buf, sizeof buf, "(to [%.17g, %.17g])", p.lo, p.hi); return buf;
    default: return "";
    }
}

class FieldResolver {
public:
    FieldResolver(const SceneDesc& desc, const RenderScene& scene, FieldCache& cache, const std::string& drawn_key,
                  const std::function<Volume(const VolumeDesc&)>& load)
        : m_desc(desc), m_scene(scene), m_cache(cache), m_drawn_key(drawn_key), m_load(load) {
        for (const FieldDesc& f : desc.fields) m_fields[f.name] = &f;
    }

    // What `name`'s data is made of, as a cache key ("" when not cacheable), without making it.
    std::string key_of(const std::string& name) const {
        if (name == m_scene.volumes.front().name) return m_drawn_key.empty() ? "" : "volume:" + m_drawn_key;
        const FieldDesc& f = *m_fields.at(name);
        if (!f.derive) return f.source.data_key.empty() ? "" : "load:" + f.source.data_key;
        const std::string src = key_of(f.from);
        return src.empty() ? "" : std::string(derive_op_name(*f.derive)) + describe_params(*f.derive, f.params) + "<" + src + ">";
    }

    // The data of `name` (a [[field]], or the drawn volume), made through the cache: a cached
    // field is not remade, and neither is what it was derived from.
    std::shared_ptr<const Volume> make(const std::string& name, bool keep) {
        if (name == m_scene.volumes.front().name) {
            // The drawn volume is not a cache entry (the scene owns it): aliased, not copied.
            return std::shared_ptr<const Volume>(std::shared_ptr<const Volume>(), &m_scene.volumes.front().volume);
        }
        const FieldDesc& f = *m_fields.at(name);
        FieldStat stat;
        stat.name = f.name;
        FieldCache::Lookup got;
        if (f.derive) {
            const std::string params = describe_params(*f.derive, f.params);
            stat.what = std::string(derive_op_name(*f.derive)) + " of " + f.from + (params.empty() ? "" : " " + params);
            got = m_cache.get(key_of(name), keep, [&] { return derive_field(*make(f.from, false), *f.derive, f.params); });
            stat.state = got.cached ? "cached" : "computed";
        } else {
            stat.what = !f.source.file.empty() ? "file " + f.source.file : f.source.phantom ? "phantom" : "voxelized";
            got = m_cache.get(key_of(name), keep, [&] {
                Volume v = m_load(f.source);
                if (!f.source.filters.empty()) v = apply_filters(v, f.source.filters);
                v.geometry().origin += f.source.translate;
                return to_float_volume(v);
            });
            stat.state = got.cached ? "cached" : "loaded";
        }
        if (!keep && !m_kept.count(f.name)) stat.state = got.cached ? "cached, intermediate" : "freed";
        stat.dims = got.volume->dims();
        stat.bytes = got.volume->size_bytes();
        stat.seconds = got.seconds;
        record(stat);
        return got.volume;
    }

    void will_keep(const std::string& name) { m_kept[name] = true; }
    std::vector<FieldStat> stats() const { return m_stats; }

private:
    // One line per field: a field made once and read twice is reported once, as kept if any use kept it.
    void record(const FieldStat& s) {
        for (FieldStat& have : m_stats)
            if (have.name == s.name) {
                if (s.state != "freed" && s.state != "cached, intermediate") have.state = s.state;
                return;
            }
        m_stats.push_back(s);
    }

    const SceneDesc& m_desc;
    const RenderScene& m_scene;
    FieldCache& m_cache;
    std::string m_drawn_key;
    const std::function<Volume(const VolumeDesc&)>& m_load;
    std::map<std::string, const FieldDesc*> m_fields;
    std::map<std::string, bool> m_kept;
    std::vector<FieldStat> m_stats;
};

}  // namespace

void build_fields(const SceneDesc& desc, RenderScene& scene, FieldCache& cache, const std::string& drawn_key,
                  const std::function<Volume(const VolumeDesc&)>& load) {
    if (scene.volumes.empty()) return;
    FieldResolver resolver(desc, scene, cache, drawn_key, load);
    std::map<std::string, int> index;  // field name -> scene.fields entry
    const VolumeDesc& vd = desc.volumes.front();
    VolumeObject& obj = scene.volumes.front();
    check_mode(desc, vd);
    for (const std::string* name : {&vd.opacity_field, &vd.material_field})
        if (!name->empty() && *name != vd.name) resolver.will_keep(*name);
    auto use = [&](const std::string& name) -> int {
        if (name.empty() || name == vd.name) return -1;
        if (auto it = index.find(name); it != index.end()) return it->second;
        const FieldDesc* fd = nullptr;
        for (const FieldDesc& f : desc.fields)
            if (f.name == name) fd = &f;
        SceneField f;
        f.name = name;
        f.volume = resolver.make(name, true);
        f.sampling = fd->source.sampling;
        f.sampling_data = prepare_sampling(*f.volume, f.sampling);
        f.outside = float(fd->outside.value_or(f.volume->min_value()));
        const double lo = f.volume->min_value(), hi = f.volume->max_value();
        const double range = std::isfinite(hi - lo) ? hi - lo : 1.0;
        f.zero_gradient = float(1e-6 * std::max(range, 1e-12) / f.volume->geometry().min_spacing());
        scene.fields.push_back(std::move(f));
        return index[name] = int(scene.fields.size() - 1);
    };
    obj.opacity_field = use(vd.opacity_field);
    obj.material_field = use(vd.material_field);
    scene.stats.fields = resolver.stats();
    for (const SceneField& f : scene.fields) {
        const SamplingData* d = f.sampling_data.get();
        scene.stats.field_bytes += f.volume->size_bytes() +
                                   (d ? d->coefficients.size() * sizeof(float) + d->gradients.size() * sizeof(Vec3f) : 0);
    }
}

std::vector<uint8_t> field_occupancy(const VolumeObject& obj, const SceneField& f, const OpacityClassifier& opacity) {
    const std::vector<Vec2f> ranges = field_cell_ranges(obj, f);
    std::vector<uint8_t> occupied(ranges.size(), 0);
    for (size_t c = 0; c < ranges.size(); ++c)
        occupied[c] = ranges[c].x <= ranges[c].y && opacity.max_alpha(ranges[c].x, ranges[c].y) > 0.f;
    return occupied;
}

std::vector<Vec2f> field_cell_ranges(const VolumeObject& obj, const SceneField& f) {
    const MacrocellGrid& cells = obj.macrocells;
    const Vec3i n = cells.cells();
    const GridGeometry& drawn = obj.volume.geometry();
    const GridGeometry& fg = f.volume->geometry();
    const Vec3i fd = fg.dims;
    const bool cubic = f.sampling.reconstruction == Reconstruction::tricubic_bspline ||
                       f.sampling.reconstruction == Reconstruction::catmull_rom;
    const int widen = cubic ? 2 : 1;
    const float* data = f.volume->data<float>();
    const double C = MacrocellGrid::kCellSize;
    std::vector<Vec2f> ranges(size_t(n.x) * size_t(n.y) * size_t(n.z));
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const Vec3d ilo = Vec3d(x, y, z) * C, ihi = glm::min(Vec3d(x + 1, y + 1, z + 1) * C, Vec3d(drawn.dims - 1));
                Vec3d flo(1e300), fhi(-1e300);
                for (int c = 0; c < 8; ++c) {
                    const Vec3d w = drawn.world_from_index(Vec3d(c & 1 ? ihi.x : ilo.x, c & 2 ? ihi.y : ilo.y, c & 4 ? ihi.z : ilo.z));
                    const Vec3d p = fg.index_from_world(w);
                    flo = glm::min(flo, p);
                    fhi = glm::max(fhi, p);
                }
                float lo = INFINITY, hi = -INFINITY;
                bool outside = false;
                Vec3i a, b;
                for (int k = 0; k < 3; ++k) {
                    if (flo[k] < 0.0 || fhi[k] > double(fd[k] - 1)) outside = true;
                    a[k] = int(std::clamp(std::floor(flo[k]) - widen + 1, 0.0, double(fd[k] - 1)));
                    b[k] = int(std::clamp(std::ceil(fhi[k]) + widen - 1, 0.0, double(fd[k] - 1)));
                }
                const bool overlaps = fhi.x >= 0.0 && fhi.y >= 0.0 && fhi.z >= 0.0 && flo.x <= fd.x - 1 && flo.y <= fd.y - 1 && flo.z <= fd.z - 1;
                if (overlaps)
                    for (int k = a.z; k <= b.z; ++k)
                        for (int j = a.y; j <= b.y; ++j)
                            for (int i = a.x; i <= b.x; ++i) {
                                const float v = data[(size_t(k) * size_t(fd.y) + size_t(j)) * size_t(fd.x) + size_t(i)];
                                if (v < lo) lo = v;
                                if (v > hi) hi = v;
                            }
                if (outside) {
                    lo = std::min(lo, f.outside);
                    hi = std::max(hi, f.outside);
                }
                if (f.sampling.reconstruction == Reconstruction::catmull_rom && lo <= hi) {
                    // Catmull-Rom overshoots its samples (by under half their spread in 3-D).
                    const float spread = hi - lo;
                    lo -= spread;
                    hi += spread;
                }
                ranges[cells.cell_index(x, y, z)] = Vec2f(lo, hi);
            }
    return ranges;
}

}  // namespace voxray
