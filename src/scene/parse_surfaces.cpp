// The scene's surfaces: [[mesh]], [[csg]] (the tree itself is parsed by csg/parse_csg) and the
// scene-wide [[clip]] cut-aways, with the surface material they share.
#include "parse_surfaces.h"

#include <filesystem>

#include "parse_dispersion.h"
#include "voxray/scene/parse_colour.h"
#include "voxray/shading/bsdf/metals.h"
#include "voxray/csg/parse_csg.h"
#include "voxray/scene/parse_transform.h"

namespace voxray::scene {

namespace {

std::vector<std::string> with(std::vector<std::string> keys, const std::vector<std::string>& more) {
    keys.insert(keys.end(), more.begin(), more.end());
    return keys;
}

}  // namespace

std::string resolve_scene_path(const std::string& scene_dir, const std::string& file) {
    namespace fs = std::filesystem;
    const fs::path p(file);
    if (p.is_absolute() || scene_dir.empty()) return p.string();
    return (fs::path(scene_dir) / p).lexically_normal().string();
}

SurfaceMaterial parse_surface_material(TableReader r, std::shared_ptr<const Spectrum>& color_spectrum) {
    SurfaceMaterial m;
    if (auto v = r.choice("model", {"blinn-phong", "pbr", "lambertian", "conductor", "dielectric", "plastic"})) {
        const std::string& s = *v;
        m.model = s == "pbr" ? SurfaceModel::pbr : s == "lambertian" ? SurfaceModel::lambertian
                : s == "conductor" ? SurfaceModel::conductor : s == "dielectric" ? SurfaceModel::dielectric
                : s == "plastic" ? SurfaceModel::plastic : SurfaceModel::blinn_phong;
    }
    if (auto c = parse_colour(r, "color", ColourRole::reflectance)) {
        m.color = c->rgb;
        color_spectrum = c->spectrum;
    }
    if (auto v = r.number("opacity", 0.0, 1.0)) m.opacity = float(*v);
    if (auto v = r.number("ambient", 0.0)) m.ambient = float(*v);
    if (auto v = r.number("diffuse", 0.0)) m.diffuse = float(*v);
    if (auto v = r.number("specular", 0.0)) m.specular = float(*v);
    if (auto v = r.number("shininess", 0.0, 1e4)) m.shininess = float(*v);
    if (auto v = r.number("roughness", 0.0, 1.0)) m.roughness = float(*v);
    if (auto v = r.number("metallic", 0.0, 1.0)) m.metallic = float(*v);
    if (r.has("ior")) {
        if (m.model != SurfaceModel::dielectric && m.model != SurfaceModel::plastic)
            r.fail("ior", "is read by model = \"dielectric\" and \"plastic\"");
        double ior = 0.0;
        const toml::node* node = r.table().get("ior");
        if (const toml::table* t = node && node->is_table() ? r.subtable("ior") : nullptr) {
            m.dispersion = parse_dispersion(TableReader(*t, r.file(), "[material.ior]", {"cauchy", "sellmeier", "glass"}));
            ior = m.dispersion->index(kDLineNm);
        } else {
            ior = *r.number("ior");
        }
        if (!(ior > 0.0) || ior > 10.0)
            r.fail("ior", "an index of refraction lies in (0, 10] (glass 1.5, water 1.33, resins 1.5-1.6), got " + std::to_string(ior));
        m.ior = float(ior);
    }
    if (auto v = r.string("metal")) {
        if (m.model != SurfaceModel::conductor) r.fail("metal", "is read by model = \"conductor\"");
        Vec3f eta, k;
        if (!conductor_ior(*v, eta, k)) {
            std::string known;
            for (const std::string& name : known_metals()) known += (known.empty() ? "" : ", ") + name;
            const std::string hint = did_you_mean(*v, known_metals());
            r.fail("metal", "unknown metal '" + *v + "'" + (hint.empty() ? "" : " (" + hint + ")") + "; known: " + known);
        }
        m.metal = *v;
    }
    r.finish();
    return m;
}

const std::vector<std::string>& surface_material_keys() {
    static const std::vector<std::string> keys = {"model",    "color",     "opacity",   "ambient",  "diffuse", "specular",
                                                  "shininess", "roughness", "metallic", "ior",     "metal"};
    return keys;
}

// [mesh.color_by]: a per-vertex scalar of the file drawn through a colour map.
ColorByDesc parse_color_by(TableReader r) {
    ColorByDesc c;
    auto scalar = r.string("scalar");
    if (!scalar) r.fail("scalar", "is required: the name of a vertex property of the mesh file, e.g. \"deviation\"");
    c.scalar = *scalar;
    if (auto m = r.choice("map", color_map_names())) parse_color_map(*m, c.map);
    if (auto range = r.numbers("range", 2, 2)) {
        if (!((*range)[0] < (*range)[1])) r.fail("range", "must be [low, high] with low < high");
        c.lo = float((*range)[0]), c.hi = float((*range)[1]);
    }
    if (auto b = r.number("band", 0.0)) c.band = float(*b);
    if (auto v = r.vec3("band_color", true)) c.band_color = Vec3f(*v);
    if (auto v = r.vec3("no_data_color", true)) c.no_data_color = Vec3f(*v);
    r.finish();
    return c;
}

MeshDesc parse_mesh(TableReader r, const std::string& scene_dir, int index) {
    MeshDesc m;
    m.loc = r.loc();
    m.name = r.string("name").value_or("mesh" + std::to_string(index));
    auto file = r.string("file");
    if (!file) r.fail("file", "is required: the mesh file (.stl, .obj, .ply, .3mf, optionally .gz)");
    m.file = resolve_scene_path(scene_dir, *file);
    m.mm_per_unit = parse_units(r);
    if (auto t = parse_transform(r)) m.world_from_object = *t;
    if (const toml::table* t = r.subtable("material"))
        m.material = parse_surface_material(TableReader(*t, r.file(), "[mesh.material]", surface_material_keys()), m.color_spectrum);
    if (auto v = r.boolean("clip")) m.clip = *v;
    if (const toml::table* t = r.subtable("color_by"))
        m.color_by = parse_color_by(TableReader(*t, r.file(), "[mesh.color_by]",
                                                {"scalar", "map", "range", "band", "band_color", "no_data_color"}));
    r.finish();
    return m;
}

CsgDesc parse_csg_solid(TableReader r, const std::string& scene_dir, int index) {
    CsgDesc c;
    c.loc = r.loc();
    c.name = r.string("name").value_or("csg" + std::to_string(index));
    const toml::table* tree = r.subtable("tree");
    if (!tree)
        r.fail("tree", "is required: e.g. [csg.tree] op = \"difference\", children = [{primitive = \"box\", ...}, ...]");
    c.tree = parse_csg_node(*tree, r.file(), scene_dir, c.mesh_files);
    if (const toml::table* t = r.subtable("material"))
        c.material = parse_surface_material(TableReader(*t, r.file(), "[csg.material]", surface_material_keys()), c.color_spectrum);
    if (auto v = r.boolean("clip")) c.clip = *v;
    r.finish();
    return c;
}

ClipDesc parse_clip(TableReader r) {
    ClipDesc c;
    c.loc = r.loc();
    const std::string shape = r.choice("shape", {"plane", "box"}).value_or("plane");
    c.shape = shape == "box" ? ClipShape::box : ClipShape::plane;
    if (c.shape == ClipShape::plane) {
        if (r.has("min") || r.has("max")) r.fail(r.has("min") ? "min" : "max", "belongs to shape = \"box\"");
        if (auto p = r.vec3("point")) c.point = Vec3f(*p);
        auto n = r.vec3("normal");
        if (!n) r.fail("normal", "is required: the direction of the side that is cut away");
        if (glm::length(*n) == 0.0) r.fail("normal", "must not be the zero vector");
        c.normal = Vec3f(glm::normalize(*n));
    } else {
        if (r.has("point") || r.has("normal")) r.fail(r.has("point") ? "point" : "normal", "belongs to shape = \"plane\"");
        auto lo = r.vec3("min"), hi = r.vec3("max");
        if (!lo || !hi) r.fail(lo ? "max" : "min", "is required for a box clip (min = [x, y, z], max = [x, y, z])");
        if (!(lo->x < hi->x && lo->y < hi->y && lo->z < hi->z)) r.fail("max", "must exceed min on every axis");
        c.box = Bounds3f{Vec3f(*lo), Vec3f(*hi)};
        if (auto k = r.choice("keep", {"outside", "inside"})) c.keep_inside = *k == "inside";
    }
    if (auto v = r.boolean("volumes")) c.volumes = *v;
    if (auto v = r.boolean("surfaces")) c.surfaces = *v;
    r.finish();
    return c;
}

const std::vector<std::string>& mesh_keys() {
    static const std::vector<std::string> keys = with({"name", "file", "units", "material", "clip", "color_by"}, kTransformKeys);
    return keys;
}
const std::vector<std::string>& csg_keys() {
    static const std::vector<std::string> keys = {"name", "tree", "material", "clip"};
    return keys;
}
const std::vector<std::string>& clip_keys() {
    static const std::vector<std::string> keys = {"shape", "point", "normal", "min", "max", "keep", "volumes", "surfaces"};
    return keys;
}

}  // namespace voxray::scene
