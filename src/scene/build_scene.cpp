// SceneDesc -> RenderScene: load what the scene names and build only what it uses.
#include <bit>
#include <chrono>

#include <tbb/parallel_for.h>

#include "build_fields.h"
#include "build_surfaces.h"
#include "voxray/scene/render_scene.h"
#include "voxray/core/seconds_since.h"
#include "voxray/volume/filters/volume_filters.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/gradient_statistics.h"

namespace voxray {

namespace {

Volume load_volume(const SceneDesc& desc, const VolumeDesc& d, const VolumeReadOptions& base,
                   std::vector<std::string>& warnings) {
    if (d.phantom) return make_phantom(*d.phantom);
    if (d.voxelize) return voxelize_scene_object(desc, *d.voxelize, warnings);
    VolumeReadOptions opts = base;
    if (d.raw) opts.raw = d.raw;
    if (!d.dicom_series.empty()) opts.dicom_series = d.dicom_series;
    opts.dicom_resample = opts.dicom_resample || d.dicom_resample;
    if (!d.grid.empty()) opts.grid = d.grid;
    try {
        return read_volume(d.file, opts);
    } catch (const Error& e) {
        // The reader names the file; say which scene entry asked for it.
        throw Error(std::string(e.what()) + "\n  (volume '" + d.name + "' at " + d.loc.str() + ")");
    }
}

// Frames the bounds from the scene's view direction: the closest eye (perspective) or the
// smallest view (orthographic) that keeps all eight corners of the box in the image, plus 5%.
void frame_camera(const SceneDesc& desc, const Bounds3f& bounds, CameraDesc& cam) {
    const Vec3d center(bounds.center());
    const Vec3d forward = glm::normalize(desc.auto_view_dir);
    if (glm::length(glm::cross(forward, cam.up)) < 1e-6) cam.up = std::abs(forward.z) < 0.9 ? Vec3d(0, 0, 1) : Vec3d(0, 1, 0);
    const Vec3d right = glm::normalize(glm::cross(forward, cam.up));
    const Vec3d up = glm::cross(right, forward);
    const double aspect = double(desc.film.width) / double(desc.film.height);
    const double tan_h = std::tan(0.5 * cam.fov_deg * kPi / 180.0), tan_w = tan_h * aspect;
    double distance = 1e-6, half_h = 1e-6;
    for (int c = 0; c < 8; ++c) {
        const Vec3d corner(c & 1 ? bounds.hi.x : bounds.lo.x, c & 2 ? bounds.hi.y : bounds.lo.y,
                           c & 4 ? bounds.hi.z : bounds.lo.z);
        const Vec3d r = corner - center;
        const double x = std::abs(glm::dot(r, right)), y = std::abs(glm::dot(r, up)), z = glm::dot(r, forward);
        distance = std::max({distance, x / tan_w - z, y / tan_h - z});
        half_h = std::max({half_h, y, x / aspect});
    }
    const double radius = 0.5 * double(glm::length(bounds.extent()));
    if (cam.projection == Projection::perspective) {
        cam.position = center - forward * (1.05 * distance);
    } else {
        cam.position = center - forward * (3.0 * radius + 1.0);
        if (cam.view_height <= 0.0) cam.view_height = 2.1 * half_h;
    }
    cam.look_at = center;
}

// The camera a desc asks for, on the scene's bounds: framed from its view direction when it gives
// no position; an orthographic view without a height sees the whole scene.
void place_camera(const SceneDesc& desc, const Bounds3f& bounds, CameraDesc& cam) {
    if (desc.camera_auto) frame_camera(desc, bounds, cam);
    else if (cam.projection == Projection::orthographic && cam.view_height <= 0.0)
        cam.view_height = 1.05 * double(glm::length(bounds.extent()));
}

// World bounds of the macrocells the classification leaves visible, so automatic framing fits
// what will be seen rather than the whole grid; the whole grid when nothing is visible.
Bounds3f visible_bounds(const VolumeObject& obj) {
    const GridGeometry& g = obj.volume.geometry();
    const Vec3i cells = obj.macrocells.cells();
    Vec3i lo(INT32_MAX), hi(-1);
    for (int z = 0; z < cells.z; ++z)
        for (int y = 0; y < cells.y; ++y)
            for (int x = 0; x < cells.x; ++x)
                if (obj.occupied[obj.macrocells.cell_index(x, y, z)]) {
                    lo = glm::min(lo, Vec3i(x, y, z));
                    hi = glm::max(hi, Vec3i(x, y, z));
                }
    if (hi.x < 0) return g.world_bounds();
    const double C = MacrocellGrid::kCellSize;
    const Vec3d ilo = Vec3d(lo) * C, ihi = glm::min(Vec3d(hi + 1) * C, Vec3d(g.dims - 1));
    Bounds3f b;
    for (int c = 0; c < 8; ++c)
        b.expand(Vec3f(g.world_from_index(Vec3d(c & 1 ? ihi.x : ilo.x, c & 2 ? ihi.y : ilo.y, c & 4 ? ihi.z : ilo.z))));
    return b;
}

// The scene's colours in the film's colour mode and working space (colour/colour_mode.h).
LinearMaterial in_film(const LinearMaterial& m, const FilmColourTransform& to_film) {
    std::vector<MaterialPoint> points = m.points();
    for (MaterialPoint& p : points) p.material.color = to_film(p.material.color, p.spectrum != nullptr);
    return LinearMaterial(std::move(points));
}

// The ray caster's reading of the path tracer's lights (shading/light.h): an environment lights
// as an ambient light of its mean radiance, sphere and rect lights as point lights at their
// centres (a rect towards its front); a sun's angular radius is ignored.
std::vector<Light> ray_caster_lights(std::vector<Light> lights, EnvironmentMapCache& maps) {
    for (Light& l : lights) {
        if (l.type == LightType::environment) {
            if (!l.file.empty()) l.color *= maps.get(l.file, l.loc)->mean_radiance();
            l.type = LightType::ambient;
        } else if (l.type == LightType::sphere || l.type == LightType::rect) {
            l.type = LightType::point;
        }
    }
    return lights;
}

// The path tracer computes in rgb, or spectrally (hero paths of four wavelengths, or bins,
// docs/spectral-paths.md); what it would read as RGB in a spectral render is refused.
void check_path_mode(const SceneDesc& desc) {
    if (desc.render.mode != RayMode::path) return;
    const SourceLoc mode_loc = desc.render.mode_loc.file.empty() ? SourceLoc{desc.path, 1, 1} : desc.render.mode_loc;
    if (desc.film.colour == ColourMode::xyz)
        throw Error(mode_loc, "[render] mode = \"path\" computes in film.colour = \"rgb\" or \"spectral\" (or \"luv\" "
                              "transfer-function colours); XYZ paths are not implemented");
    if (desc.film.colour != ColourMode::spectral) return;
    const SpectralSamplingDesc& sp = desc.film.spectral;
    const bool hero = sp.method == WavelengthSampling::hero || !sp.method_given;
    if (hero && sp.wavelengths_given && sp.wavelengths != kPathWavelengths)
        throw Error(mode_loc, "a spectral path carries " + std::to_string(kPathWavelengths) + " wavelengths (a hero and three "
                              "rotated companions, its colour lanes): film.spectral.wavelengths = " +
                              std::to_string(kPathWavelengths) + " or leave it out (or sampling = \"bins\")");
    for (const Light& l : desc.lights)
        if (l.type == LightType::environment && !l.file.empty())
            throw Error(l.loc, "an environment map is RGB; spectral paths light with uniform environments, "
                               "illuminants and RGB colours only (use film.colour = \"rgb\")");
    for (const VolumeDesc& v : desc.volumes)
        if (v.medium.albedo)
            throw Error(v.medium.loc, "[volume.medium] albedo is RGB: in a spectral path render give the colour "
                                      "through [volume.material] (lifted to a spectrum), or use film.colour = \"rgb\"");
    auto check_glass = [&](const SurfaceMaterial& m, const SourceLoc& loc) {
        if (!hero && m.dispersion && m.model == SurfaceModel::dielectric)
            throw Error(loc, "a dispersive glass needs hero wavelengths along the path: film.spectral.sampling = \"hero\"");
    };
    for (const MeshDesc& m : desc.meshes) check_glass(m.material, m.loc);
    for (const CsgDesc& c : desc.solids) check_glass(c.material, c.loc);
}

// Checked before anything is loaded, so a bad scene fails at once. (Not at parsing: programs
// parse a scene's settings and add in-memory meshes before building it.)
void check_volume_count(const SceneDesc& desc) {
    if (desc.volumes.empty() && !desc.has_surfaces())
        throw Error(SourceLoc{desc.path, 1, 1}, "the scene has nothing to render: add a [[volume]], [[mesh]] or [[csg]]");
    if (desc.volumes.size() > 1)
        throw Error(desc.volumes[1].loc,
                    "a scene draws one [[volume]]; give further volumes as [[field]] tables (registered by their world "
                    "coordinates) and name them in [volume.opacity] field = ... or [volume.material] field = ...");
}

// Two-level rendering: objects and the two_level mode go together.
void check_objects(const SceneDesc& desc) {
    for (const VolumeDesc& v : desc.volumes)
        if (!v.objects.empty() && desc.render.mode != RayMode::two_level)
            throw Error(v.objects.front().loc, "[[volume.object]] tables are drawn by [render] mode = \"two_level\"");
    if (desc.render.mode == RayMode::two_level && (desc.volumes.empty() || desc.volumes.front().objects.empty()))
        throw Error(SourceLoc{desc.path, 1, 1}, "[render] mode = \"two_level\" needs [[volume.object]] tables in the [[volume]]");
}

// The label volume of a two-level volume, read with the scene's memory cap.
std::shared_ptr<const Volume> load_labels(const VolumeDesc& d, const VolumeReadOptions& options) {
    VolumeReadOptions opts;
    opts.memory_cap_bytes = options.memory_cap_bytes;
    try {
        return std::make_shared<const Volume>(read_volume(d.labels, opts));
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + "\n  (labels of volume '" + d.name + "' at " + d.loc.str() + ")");
    }
}

// Per macrocell: can a sample in it contribute? It holds a voxel of an object that is not
// drawn in DVR (mip, xray, contour, isosurface and clipped parts see every sample of their
// segment), or of a DVR object whose transfer function is non-zero over the cell's value range.
// Two-level rays skip the other cells (their segments end there anyway).
// Also fills set.cell_object: the one object all of a cell's voxels belong to, else 0.
std::vector<uint8_t> object_occupancy(const VolumeObject& obj, ObjectSet& set) {
    const MacrocellGrid& cells = obj.macrocells;
    const size_t count = size_t(cells.cells().x) * size_t(cells.cells().y) * size_t(cells.cells().z);
    std::vector<uint8_t> occupied(count, 0);
    std::vector<uint64_t> dvr_objects(count, 0);  // bit o: DVR object o has a voxel in the cell
    constexpr uint32_t kUnset = 0xffffffffu, kMixed = 0xfffffffeu;
    std::vector<uint32_t> sole(count, kUnset);
    const int C = MacrocellGrid::kCellSize;
    const Vec3i n = cells.cells();
    auto needs_every_sample = [](const ObjectDesc& o) {
        if (o.mode != LocalMode::dvr) return true;
        for (const ObjectClip& c : o.clips)
            if (c.mode && *c.mode != LocalMode::dvr) return true;
        return false;
    };
    size_t v = 0;
    for (int k = 0; k < set.dims.z; ++k)
        for (int j = 0; j < set.dims.y; ++j)
            for (int i = 0; i < set.dims.x; ++i, ++v) {
                const uint16_t id = set.ids[v];
                const bool every = id != 0 && (id > 64 || needs_every_sample(set.objects[id - 1u]));
                // A voxel on a cell face belongs to the cells on both sides.
                for (int dz = 0; dz < 2; ++dz)
                    for (int dy = 0; dy < 2; ++dy)
                        for (int dx = 0; dx < 2; ++dx) {
                            const Vec3i c(i / C - (dx && i % C == 0), j / C - (dy && j % C == 0), k / C - (dz && k % C == 0));
                            if (c.x < 0 || c.y < 0 || c.z < 0 || c.x >= n.x || c.y >= n.y || c.z >= n.z) continue;
                            const size_t cell = cells.cell_index(c.x, c.y, c.z);
                            sole[cell] = sole[cell] == kUnset || sole[cell] == id ? id : kMixed;
                            if (id == 0) continue;
                            if (every) occupied[cell] = 1;
                            else dvr_objects[cell] |= uint64_t(1) << (id - 1u);
                        }
            }
    for (size_t cell = 0; cell < count; ++cell)
        for (uint64_t bits = dvr_objects[cell]; bits && !occupied[cell]; bits &= bits - 1) {
            const ObjectDesc& o = set.objects[size_t(std::countr_zero(bits))];
            const OpacityClassifier& tf = o.classifier ? *o.classifier : obj.opacity;
            if (tf.max_alpha(cells.min(cell), cells.max(cell)) > 0.f) occupied[cell] = 1;
        }
    set.cell_object.resize(count);
    for (size_t cell = 0; cell < count; ++cell) set.cell_object[cell] = sole[cell] < 65536u ? uint16_t(sole[cell]) : 0;
    return occupied;
}

}  // namespace

namespace {
// The width the default classifiers spread over: the value range, or for a constant volume a
// width still resolvable in float at that value (so their points increase strictly).
float default_width(float lo, float hi) {
    return std::max(hi - lo, std::max(1.f, std::abs(lo)) * 1e-3f);
}
}  // namespace

LinearOpacity default_opacity(double lo, double hi) {
    const float a = float(lo), r = default_width(float(lo), float(hi));
    return LinearOpacity({{a, 0.f, 0.f}, {a + 0.3f * r, 0.f, 0.f}, {a + r, 0.6f, 0.f}});
}

LinearMaterial default_material(double lo, double hi) {
    const Material bone{Vec3f(0.95f, 0.9f, 0.82f), 0.2f, 0.7f, 0.3f, 20.f};
    const float a = float(lo);
    return LinearMaterial({{a, bone, 0.f}, {a + default_width(a, float(hi)), bone, 0.f}});
}

namespace {
RenderScene build_scene_from(const SceneDesc& desc, std::vector<Volume> volumes, FieldCache* cache,
                             const VolumeReadOptions& read_options, const std::string& drawn_key);
}  // namespace

RenderScene build_scene(const SceneDesc& desc, const VolumeReadOptions& read_options, FieldCache* cache) {
    check_volume_count(desc);
    check_objects(desc);
    check_path_mode(desc);
    auto t0 = std::chrono::steady_clock::now();
    std::vector<Volume> volumes;
    std::vector<std::string> warnings;
    for (const VolumeDesc& d : desc.volumes) volumes.push_back(load_volume(desc, d, read_options, warnings));
    SceneDesc with_labels = desc;
    for (VolumeDesc& d : with_labels.volumes)
        if (!d.labels.empty() && !d.label_volume) d.label_volume = load_labels(d, read_options);
    const double load_seconds = seconds_since(t0);
    RenderScene scene = build_scene_from(with_labels, std::move(volumes), cache, read_options,
                                         desc.volumes.empty() ? std::string() : desc.volumes.front().data_key);
    scene.stats.load_seconds = load_seconds;
    scene.warnings.insert(scene.warnings.begin(), warnings.begin(), warnings.end());
    return scene;
}

RenderScene build_scene(const SceneDesc& desc, std::vector<Volume> volumes, FieldCache* cache,
                        const VolumeReadOptions& read_options) {
    return build_scene_from(desc, std::move(volumes), cache, read_options, std::string());
}

namespace {

RenderScene build_scene_from(const SceneDesc& desc, std::vector<Volume> volumes, FieldCache* cache,
                             const VolumeReadOptions& read_options, const std::string& drawn_key) {
    if (volumes.size() != desc.volumes.size()) throw Error("build_scene: one volume per [[volume]] entry is needed");
    check_volume_count(desc);
    check_objects(desc);
    check_path_mode(desc);
    RenderScene scene;
    scene.desc = desc;
    scene.camera = desc.camera;
    for (size_t i = 0; i < volumes.size(); ++i) {
        VolumeObject obj;
        obj.name = desc.volumes[i].name;
        obj.volume = std::move(volumes[i]);
        if (!desc.volumes[i].filters.empty()) obj.volume = apply_filters(obj.volume, desc.volumes[i].filters);
        obj.volume.geometry().origin += desc.volumes[i].translate;
        obj.volume.update_range();
        scene.volumes.push_back(std::move(obj));
    }

    // The fields the classifiers read, made now (and only those); a private cache when the
    // caller keeps none, so nothing outlives this build but what the scene holds.
    FieldCache own_cache;
    FieldCache& fields = cache ? *cache : own_cache;
    fields.begin_build();
    std::vector<std::string> field_warnings;
    build_fields(desc, scene, fields, drawn_key,
                 [&](const VolumeDesc& d) { return load_volume(desc, d, read_options, field_warnings); });
    fields.end_build();
    scene.warnings.insert(scene.warnings.end(), field_warnings.begin(), field_warnings.end());

    auto t1 = std::chrono::steady_clock::now();
    const FilmColourTransform to_film = film_colour_transform(desc.film.colour, desc.film.working_space);
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        const VolumeDesc& d = desc.volumes[i];
        VolumeObject& obj = scene.volumes[i];
        const double lo = obj.volume.min_value(), hi = obj.volume.max_value();
        // A classifier reading another field is placed on that field's values by default.
        const Volume& opacity_values = obj.opacity_field >= 0 ? *scene.fields[size_t(obj.opacity_field)].volume : obj.volume;
        const Volume& material_values = obj.material_field >= 0 ? *scene.fields[size_t(obj.material_field)].volume : obj.volume;
        obj.opacity = d.opacity ? *d.opacity : default_opacity(opacity_values.min_value(), opacity_values.max_value());
        obj.material = in_film(d.material ? *d.material : default_material(material_values.min_value(), material_values.max_value()), to_film);
        if (desc.film.colour == ColourMode::luv) obj.material.interpolate_colour_in_luv(desc.film.working_space);
        obj.step_voxels = d.step;
        obj.opacity_unit_mm = d.opacity_unit_distance ? *d.opacity_unit_distance : float(obj.volume.geometry().min_spacing());
        obj.jitter = d.jitter;
        obj.shading = d.shading;
        obj.termination = d.termination;
        obj.sampling = d.sampling;
        obj.sampling_data = prepare_sampling(obj.volume, obj.sampling);
        obj.clip_planes = d.clip_planes;
        obj.object_id = uint32_t(i + 1);
        // A gradient this small against the data's range per millimetre is numerical noise:
        // shade such samples as unlit-flat (shading/blinn_phong.h).
        obj.zero_gradient = float(1e-6 * std::max(hi - lo, 1e-12) / obj.volume.geometry().min_spacing());
        if (obj.opacity.needs_gradient() && obj.opacity_field < 0) {
            const double g = max_gradient_magnitude(obj.volume, obj.sampling, obj.sampling_data.get());
            obj.gradient_normalisation = g > 0.0 ? float(1.0 / g) : 0.f;
            // The Levoy isovalue classifier's thickness is in voxels: give it value per voxel.
            obj.opacity.set_gradient_max(float(g * obj.volume.geometry().min_spacing()));
        } else if (obj.opacity.needs_gradient()) {
            SceneField& f = scene.fields[size_t(obj.opacity_field)];
            const double g = max_gradient_magnitude(*f.volume, f.sampling, f.sampling_data.get());
            f.gradient_normalisation = g > 0.0 ? float(1.0 / g) : 0.f;
            obj.opacity.set_gradient_max(float(g * f.volume->geometry().min_spacing()));
        }
        obj.macrocells = MacrocellGrid(obj.volume, obj.sampling, obj.sampling_data.get());
        obj.occupied = obj.opacity_field >= 0
                           ? field_occupancy(obj, scene.fields[size_t(obj.opacity_field)], obj.opacity)
                           : obj.macrocells.occupancy([&](float a, float b) { return obj.opacity.max_alpha(a, b); });
        if (desc.render.mode == RayMode::dvr && obj.opacity_field < 0 && d.objects.empty()) {
            obj.fine_cells = MacrocellGrid(obj.volume, obj.sampling, obj.sampling_data.get(), MacrocellGrid::kFineCellSize);
            obj.fine_occupied = obj.fine_cells.occupancy([&](float a, float b) { return obj.opacity.max_alpha(a, b); });
        }
        if (desc.render.mode == RayMode::path) {
            // Surface-like scattering weighs the gradient normalised as the classifiers see it.
            if (d.medium.surface_scattering > 0.f && obj.gradient_normalisation == 0.f && obj.opacity_field < 0) {
                const double g = max_gradient_magnitude(obj.volume, obj.sampling, obj.sampling_data.get());
                obj.gradient_normalisation = g > 0.0 ? float(1.0 / g) : 0.f;
            } else if (d.medium.surface_scattering > 0.f && obj.opacity_field >= 0) {
                SceneField& f = scene.fields[size_t(obj.opacity_field)];
                if (f.gradient_normalisation == 0.f) {
                    const double g = max_gradient_magnitude(*f.volume, f.sampling, f.sampling_data.get());
                    f.gradient_normalisation = g > 0.0 ? float(1.0 / g) : 0.f;
                }
            }
            std::vector<Vec2f> ranges;
            if (obj.opacity_field >= 0) ranges = field_cell_ranges(obj, scene.fields[size_t(obj.opacity_field)]);
            obj.medium = std::make_shared<const MediumGrids>(
                build_medium_grids(obj, d.medium, obj.opacity_field >= 0 ? &ranges : nullptr));
            scene.stats.medium_bytes += obj.medium->size_bytes();
        }
        if (!d.objects.empty()) {
            std::vector<ObjectDesc> objects = d.objects;
            for (ObjectDesc& o : objects) {
                if (o.material) o.material = in_film(*o.material, to_film);
                if (o.material && desc.film.colour == ColourMode::luv) o.material->interpolate_colour_in_luv(desc.film.working_space);
                if (o.classifier && o.classifier->needs_gradient()) {
                    const double g = max_gradient_magnitude(obj.volume, obj.sampling, obj.sampling_data.get());
                    o.classifier->set_gradient_max(float(g * obj.volume.geometry().min_spacing()));
                }
                o.color = to_film(o.color, o.color_spectrum != nullptr);
            }
            const std::shared_ptr<const Volume> labels = !d.label_volume && !d.labels.empty() ? load_labels(d, {}) : d.label_volume;
            try {
                ObjectSet set = build_object_set(obj.volume, labels.get(), std::move(objects));
                obj.occupied = object_occupancy(obj, set);
                obj.objects = std::make_shared<const ObjectSet>(std::move(set));
            } catch (const Error& e) {
                throw Error(std::string(e.what()) + (d.labels.empty() ? "" : "\n  (labels: " + d.labels + ")"));
            }
            // Contours, gradient modulation and gradient transfer functions see |grad f| normalised.
            bool gradient = false;
            for (const ObjectDesc& o : d.objects)
                gradient = gradient || o.mode == LocalMode::contour || o.modulate.by == ModulateBy::gradient ||
                           (o.classifier && o.classifier->needs_gradient());
            if (gradient && obj.gradient_normalisation == 0.f) {
                const double g = max_gradient_magnitude(obj.volume, obj.sampling, obj.sampling_data.get());
                obj.gradient_normalisation = g > 0.0 ? float(1.0 / g) : 0.f;
            }
            scene.stats.object_bytes += obj.objects->size_bytes();
        }
        if (desc.render.mode == RayMode::dvr) obj.occupied_samples = occupied_samples_of(obj);
        const Bounds3f b = visible_bounds(obj);
        scene.bounds.expand(b.lo);
        scene.bounds.expand(b.hi);
        scene.stats.volume_bytes += obj.volume.size_bytes();
        scene.stats.acceleration_bytes +=
            obj.macrocells.size_bytes() + obj.occupied.size() + obj.fine_cells.size_bytes() + obj.fine_occupied.size() +
            obj.occupied_samples.size_bytes();
    }

    if (desc.has_surfaces()) {
        scene.surfaces = build_surfaces(desc, uint32_t(scene.volumes.size() + 1), scene.warnings, to_film);
        scene.bounds.expand(scene.surfaces.bounds().lo);
        scene.bounds.expand(scene.surfaces.bounds().hi);
        for (const SurfaceObject& o : scene.surfaces.objects())
            if (o.mesh) scene.stats.acceleration_bytes += o.mesh->mesh().size_bytes();
    }

    scene.lights = desc.lights;
    if (scene.lights.empty()) {
        // A headlight and some ambient light. The path tracer reads intensities physically
        // (shading/light.h): a headlight of irradiance pi shows a white Lambertian surface facing
        // the camera at 1, as the ray caster's unit headlight does, under a faint uniform sky.
        const bool path = desc.render.mode == RayMode::path;
        Light head;
        head.headlight = true;
        head.intensity = path ? float(kPi) : 1.f;
        Light ambient;
        ambient.type = LightType::ambient;
        ambient.intensity = path ? 0.1f : 1.f;
        scene.lights = {head, ambient};
    }
    for (Light& l : scene.lights) l.color = to_film(l.color, l.spectrum != nullptr);
    scene.desc.film.background = to_film(desc.film.background, desc.film.background_spectrum != nullptr);
    place_camera(desc, scene.bounds, scene.camera);
    // Environment maps are read now, so a bad file fails before rendering and --stats sees them.
    scene.environment_maps = std::make_shared<EnvironmentMapCache>();
    if (desc.render.mode == RayMode::path) {
        const Vec3f forward = Vec3f(glm::normalize(scene.camera.look_at - scene.camera.position));
        for (const PathLight& l : make_path_lights(scene.lights, forward, scene.environment_maps.get()))
            scene.stats.environment_bytes += l.size_bytes();
    } else {
        scene.lights = ray_caster_lights(scene.lights, *scene.environment_maps);
    }
    scene.stats.build_seconds = seconds_since(t1);
    return scene;
}

}  // namespace

void aim_camera(RenderScene& scene, const SceneDesc& view) {
    scene.desc.camera = view.camera;
    scene.desc.camera_auto = view.camera_auto;
    scene.desc.auto_view_dir = view.auto_view_dir;
    scene.camera = view.camera;
    place_camera(scene.desc, scene.bounds, scene.camera);
}

OccupiedSamples occupied_samples_of(const VolumeObject& obj) {
    if (obj.fine_occupied.empty())
        return OccupiedSamples(obj.occupied, obj.macrocells.cells(), MacrocellGrid::kCellSize, obj.volume.dims());
    constexpr int per_fine = MacrocellGrid::kFineCellSize / kScanCellSize;
    constexpr int R = MacrocellGrid::kCellSize / MacrocellGrid::kFineCellSize;
    static_assert(MacrocellGrid::kFineCellSize % kScanCellSize == 0, "scan cells tile a fine cell");
    // The fine cells occupied where their macrocell is too (the walk samples a fine cell only then).
    const Vec3i fine = obj.fine_cells.cells(), macro = obj.macrocells.cells();
    std::vector<uint8_t> fine_occupied(obj.fine_occupied.size(), 0);
    tbb::parallel_for(0, fine.z, [&](int z) {
        for (int y = 0; y < fine.y; ++y)
            for (int x = 0; x < fine.x; ++x) {
                const size_t i = obj.fine_cells.cell_index(x, y, z);
                const size_t m = obj.macrocells.cell_index(std::min(x / R, macro.x - 1), std::min(y / R, macro.y - 1),
                                                           std::min(z / R, macro.z - 1));
                fine_occupied[i] = obj.fine_occupied[i] && obj.occupied[m] ? 1 : 0;
            }
    });
    // The scan's cells classified from the volume, inside occupied fine cells only (a scan cell
    // lies in one fine cell, whose bounds hold its own), and their distances bounded from the fine
    // cells' (an eighth of the cells for the chamfer passes).
    auto parent = [&](const Vec3i& c) {
        return obj.fine_cells.cell_index(std::min(c.x / per_fine, fine.x - 1), std::min(c.y / per_fine, fine.y - 1),
                                         std::min(c.z / per_fine, fine.z - 1));
    };
    const std::vector<uint8_t> occupied = MacrocellGrid::occupancy(
        obj.volume, obj.sampling, obj.sampling_data.get(), kScanCellSize,
        [&](float a, float b) { return obj.opacity.max_alpha(a, b); }, [&](const Vec3i& c) { return fine_occupied[parent(c)] != 0; });
    const OccupiedSamples coarse(fine_occupied, fine, MacrocellGrid::kFineCellSize, obj.volume.dims());
    return OccupiedSamples(occupied, MacrocellGrid::cells_for(obj.volume.dims(), kScanCellSize), kScanCellSize, obj.volume.dims(),
                           coarse);
}

}  // namespace voxray
