// TOML scene file -> SceneDesc. One function per section; each declares its keys, so unknown
// keys get a did-you-mean and docs/scene-format.md can be checked against the code.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "overrides.h"
#include "parse_fields.h"
#include "parse_objects.h"
#include "parse_surfaces.h"
#include "parse_volume_source.h"
#include "source_tables.h"
#include "voxray/classify/parse_classifiers.h"
#include "voxray/scene/parse_colour.h"
#include "voxray/scene/toml_reader.h"
#include "voxray/post/parse_post.h"
#include "voxray/volume/filters/volume_filters.h"
#include "voxray/volume/parse_sampling.h"
#include "voxray/scene/scene_desc.h"
#include "voxray/scene/scene_extension.h"

namespace voxray {

using scene::TableReader;

namespace {

std::vector<std::string> with_keys(std::vector<std::string> keys, const std::vector<std::string>& more) {
    keys.insert(keys.end(), more.begin(), more.end());
    return keys;
}


// Calls f(table, 1-based index) for each table of the array `key` ([[key]] sections).
template <class F>
void for_each_table(TableReader& top, const char* key, F&& f) {
    const toml::array* arr = top.array(key);
    if (!arr) return;
    int i = 0;
    for (const toml::node& n : *arr) {
        const toml::table* t = n.as_table();
        if (!t) throw Error(scene::loc_of(n, top.file()), std::string(key) + ": expected [[" + key + "]] tables");
        f(*t, ++i);
    }
}

void parse_film(TableReader r, FilmDesc& film) {
    if (auto v = r.integer("width", 1, 1 << 15)) film.width = int(*v);
    if (auto v = r.integer("height", 1, 1 << 15)) film.height = int(*v);
    if (auto v = r.integer("spp", 1, 1 << 16)) film.spp = int(*v);
    if (auto v = r.integer("seed", 0, std::numeric_limits<long long>::max())) film.seed = uint64_t(*v);
    if (auto c = scene::parse_colour(r, "background", scene::ColourRole::emission)) {
        film.background = c->rgb;
        film.background_spectrum = c->spectrum;
    }
    if (auto v = r.boolean("transparent")) film.transparent = *v;
    if (auto v = r.choice("colour", colour_mode_names())) parse_colour_mode(*v, film.colour);
    if (auto v = r.choice("working_space", working_space_names())) parse_working_space(*v, film.working_space);
    if (const toml::table* t = r.subtable("spectral")) {
        TableReader s(*t, r.file(), "[film.spectral]", {"sampling", "wavelengths"});
        if (auto v = s.choice("sampling", wavelength_sampling_names())) {
            parse_wavelength_sampling(*v, film.spectral.method);
            film.spectral.method_given = true;
        }
        if (auto v = s.integer("wavelengths", 1, 400)) {
            film.spectral.wavelengths = int(*v);
            film.spectral.wavelengths_given = true;
        }
        s.finish();
    }
    r.finish();
}

void parse_camera(TableReader r, SceneDesc& scene) {
    CameraDesc& cam = scene.camera;
    if (auto v = r.choice("projection", {"perspective", "orthographic"}))
        cam.projection = *v == "orthographic" ? Projection::orthographic : Projection::perspective;
    auto position = r.vec3("position");
    auto look_at = r.vec3("look_at");
    if (position) cam.position = *position;
    if (look_at) cam.look_at = *look_at;
    if (position && look_at && glm::length(*position - *look_at) == 0.0)
        r.fail("look_at", "must differ from position");
    scene.camera_auto = !position;
    if (auto v = r.vec3("up")) {
        if (glm::length(*v) == 0.0) r.fail("up", "must not be the zero vector");
        cam.up = *v;
    }
    if (auto v = r.vec3("view_dir")) {
        if (glm::length(*v) == 0.0) r.fail("view_dir", "must not be the zero vector");
        scene.auto_view_dir = *v;
    }
    if (auto v = r.number("fov", 1e-3, 179.0)) cam.fov_deg = *v;
    if (auto v = r.number("view_height", 1e-9)) cam.view_height = *v;
    r.finish();
}





std::string scene_dir_of(const std::string& path) {
    return path.empty() || path.front() == '<' ? std::string() : std::filesystem::path(path).parent_path().string();
}

VolumeDesc parse_volume(TableReader r, const std::string& scene_path, int index) {
    VolumeDesc v;
    v.loc = r.loc();
    v.name = r.string("name").value_or("volume" + std::to_string(index));
    scene::parse_volume_source(r, scene_path, v, "volume");
    if (auto s = r.number("step", 1e-3, 64.0)) v.step = float(*s);
    if (auto s = r.number("opacity_unit_distance", 1e-6, 1e6)) v.opacity_unit_distance = float(*s);
    if (auto s = r.boolean("jitter")) v.jitter = *s;
    if (auto s = r.boolean("shading")) v.shading = *s;
    if (auto s = r.number("termination", 0.0, 1.0)) v.termination = float(*s);
    if (const toml::array* planes = r.array("clip")) {
        int i = 0;
        for (const toml::node& n : *planes) {
            ++i;
            const toml::table* t = n.as_table();
            if (!t) throw Error(scene::loc_of(n, r.file()), "clip plane " + std::to_string(i) + ": expected a table {point = [..], normal = [..]}");
            TableReader c(*t, r.file(), "clip plane " + std::to_string(i), {"point", "normal"});
            ClipPlane plane;
            if (auto pt = c.vec3("point")) plane.point = Vec3f(*pt);
            auto normal = c.vec3("normal");
            if (!normal) c.fail("normal", "is required: the direction of the side that is cut away");
            if (glm::length(*normal) == 0.0) c.fail("normal", "must not be the zero vector");
            plane.normal = Vec3f(glm::normalize(*normal));
            c.finish();
            v.clip_planes.push_back(plane);
        }
    }
    // A table with nothing but `field` keeps the default classification, placed on that field.
    auto only_field = [](const toml::table& t) { return t.size() == 1 && t.contains("field"); };
    auto read_field = [&](const toml::table& t, const char* where) {
        TableReader f(t, r.file(), where, {"field"});
        const std::string name = f.string("field").value_or("");
        if (name.empty()) f.fail("field", "must name a [[field]] (or the volume itself)");
        return ClassifierField{name, f.loc("field")};
    };
    ClassifierField field;
    if (const toml::table* t = r.subtable("opacity")) {
        if (only_field(*t)) field = read_field(*t, "[volume.opacity]");
        else v.opacity = parse_opacity_classifier(*t, r.file(), &field);
        v.opacity_field = field.name;
        v.opacity_field_loc = field.loc;
    }
    if (const toml::table* t = r.subtable("material")) {
        field = {};
        if (only_field(*t)) field = read_field(*t, "[volume.material]");
        else v.material = parse_material_classifier(*t, r.file(), &field);
        v.material_field = field.name;
        v.material_field_loc = field.loc;
    }
    v.medium.loc = v.loc;
    if (const toml::table* t = r.subtable("medium")) v.medium = parse_medium(*t, r.file());
    scene::parse_objects(r, scene_path.empty() || scene_path.front() == '<' ? std::string() : std::filesystem::path(scene_path).parent_path().string(), v);
    r.finish();
    return v;
}

// [[light]]: shading/light.h gives what each type's keys mean to each integrator.
Light parse_light(TableReader r, const std::string& scene_dir) {
    Light l;
    l.loc = r.loc();
    auto type = r.choice("type", {"directional", "point", "ambient", "headlight", "sphere", "rect", "environment"});
    std::string t = type.value_or("directional");
    l.type = t == "point" ? LightType::point : t == "ambient" ? LightType::ambient : t == "sphere" ? LightType::sphere
           : t == "rect" ? LightType::rect : t == "environment" ? LightType::environment : LightType::directional;
    l.headlight = t == "headlight";
    // Keys that belong to other types are errors, not silently ignored.
    auto only_for = [&](const char* key, bool allowed, const char* types) {
        if (r.has(key) && !allowed) r.fail(key, "is a key of " + std::string(types) + " lights, not of type \"" + t + "\"");
    };
    only_for("angular_radius", l.type == LightType::directional && !l.headlight, "directional");
    only_for("radius", l.type == LightType::sphere, "sphere");
    only_for("edge_u", l.type == LightType::rect, "rect");
    only_for("edge_v", l.type == LightType::rect, "rect");
    only_for("two_sided", l.type == LightType::rect, "rect");
    only_for("file", l.type == LightType::environment, "environment");
    only_for("rotation", l.type == LightType::environment, "environment");
    if (auto d = r.vec3("direction")) {
        if (glm::length(*d) == 0.0) r.fail("direction", "must not be the zero vector");
        l.direction = Vec3f(glm::normalize(*d));
    }
    if (auto p = r.vec3("position")) l.position = Vec3f(*p);
    const bool placed = l.type == LightType::point || l.type == LightType::sphere || l.type == LightType::rect;
    if (placed && !r.has("position")) r.fail("position", "a " + t + " light needs a position (its centre, mm)");
    if (auto c = scene::parse_colour(r, "color", scene::ColourRole::emission)) {
        l.color = c->rgb;
        l.spectrum = c->spectrum;
        if (std::max({l.color.x, l.color.y, l.color.z}) <= 0.f) r.fail("color", "a light with a black colour has no power");
    }
    if (auto i = r.number("intensity", 0.0)) {
        if (!(*i > 0.0)) r.fail("intensity", "a light of intensity 0 has no power: give a value > 0 or remove the light");
        l.intensity = float(*i);
    }
    if (auto a = r.number("angular_radius", 0.0, 89.9)) l.angular_radius = float(*a * kPi / 180.0);
    if (l.type == LightType::sphere) {
        auto radius = r.number("radius", 0.0, 1e9);
        if (!radius || !(*radius > 0.0)) r.fail("radius", "a sphere light needs a radius > 0 (mm)");
        l.radius = float(*radius);
    }
    if (l.type == LightType::rect) {
        auto u = r.vec3("edge_u"), v = r.vec3("edge_v");
        if (!u || !v) r.fail(u ? "edge_v" : "edge_u", "a rect light needs both edges, edge_u and edge_v (mm), e.g. [100, 0, 0]");
        if (glm::length(glm::cross(*u, *v)) == 0.0) r.fail("edge_v", "must not be parallel to edge_u (the rect has no area)");
        l.edge_u = Vec3f(*u);
        l.edge_v = Vec3f(*v);
        if (auto b = r.boolean("two_sided")) l.two_sided = *b;
    }
    if (auto f = r.string("file")) {
        if (f->empty()) r.fail("file", "must name a lat-long environment map (.exr, .hdr, .png, ...)");
        l.file = scene::resolve_scene_path(scene_dir, *f);
        l.loc = r.loc("file");  // what goes wrong with an environment light is its map
    }
    if (auto rot = r.number("rotation", -1e6, 1e6)) l.rotation_deg = float(*rot);
    r.finish();
    return l;
}

}  // namespace

SceneDesc parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
    return parse_scene(text, path, overrides, SceneExtension{});
}

SceneDesc parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides,
                      const SceneExtension& extension) {
    toml::table root;
    try {
        root = toml::parse(text, std::string_view(path));
    } catch (const toml::parse_error& e) {
        const auto& src = e.source();
        throw Error(SourceLoc{path, int(src.begin.line), int(src.begin.column)}, std::string(e.description()));
    }
    for (const std::string& o : overrides) scene::apply_override(root, o);

    SceneDesc scene;
    scene.path = path;
    scene.source_tables = scene::source_tables(root);
    // A mill scene read by `voxray render`: say which command it is for rather than "unknown key".
    if (extension.keys.empty() && root.contains("mill"))
        throw Error(scene::loc_of(*root.get("mill"), path), "[mill] is read by `voxray mill SCENE -o DIR`, not by render");
    TableReader top(root, path, "scene",
                    with_keys({"film", "camera", "render", "volume", "field", "light", "mesh", "csg", "clip", "post"}, extension.keys));
    if (extension.parse) extension.parse(root, path);
    if (const toml::table* t = top.subtable("film"))
        parse_film(TableReader(*t, path, "[film]", {"width", "height", "spp", "seed", "background", "transparent", "colour", "spectral", "working_space"}), scene.film);
    if (const toml::table* t = top.subtable("camera"))
        parse_camera(TableReader(*t, path, "[camera]", {"projection", "position", "look_at", "up", "view_dir", "fov", "view_height"}), scene);
    if (const toml::table* t = top.subtable("render"))
        scene.render = parse_render_desc(*t, path);
    if (const toml::array* vols = top.array("volume")) {
        int i = 0;
        for (const toml::node& n : *vols) {
            ++i;
            const toml::table* t = n.as_table();
            if (!t) throw Error(scene::loc_of(n, path), "volume: expected [[volume]] tables");
            scene.volumes.push_back(parse_volume(
                TableReader(*t, path, "[[volume]] #" + std::to_string(i),
                            with_keys({"name", "step", "opacity_unit_distance", "jitter", "shading", "termination", "clip", "opacity", "material", "medium"},
                                      with_keys(scene::volume_source_keys(), scene::object_volume_keys()))),
                path, i));
        }
    }
    if (const toml::array* lights = top.array("light")) {
        int i = 0;
        for (const toml::node& n : *lights) {
            ++i;
            const toml::table* t = n.as_table();
            if (!t) throw Error(scene::loc_of(n, path), "light: expected [[light]] tables");
            scene.lights.push_back(parse_light(TableReader(*t, path, "[[light]] #" + std::to_string(i),
                                                           {"type", "direction", "position", "color", "intensity",
                                                            "angular_radius", "radius", "edge_u", "edge_v", "two_sided",
                                                            "file", "rotation"}),
                                               scene_dir_of(path)));
        }
    }
    const std::string scene_dir =
        path.empty() || path.front() == '<' ? std::string() : std::filesystem::path(path).parent_path().string();
    for_each_table(top, "mesh", [&](const toml::table& t, int i) {
        scene.meshes.push_back(scene::parse_mesh(TableReader(t, path, "[[mesh]] #" + std::to_string(i), scene::mesh_keys()), scene_dir, i));
    });
    for_each_table(top, "csg", [&](const toml::table& t, int i) {
        scene.solids.push_back(scene::parse_csg_solid(TableReader(t, path, "[[csg]] #" + std::to_string(i), scene::csg_keys()), scene_dir, i));
    });
    for_each_table(top, "clip", [&](const toml::table& t, int i) {
        scene.clips.push_back(scene::parse_clip(TableReader(t, path, "[[clip]] #" + std::to_string(i), scene::clip_keys())));
    });
    for_each_table(top, "post", [&](const toml::table& t, int i) {
        scene.post.push_back(parse_post_step(t, path, "[[post]] #" + std::to_string(i)));
    });
    for_each_table(top, "field", [&](const toml::table& t, int i) {
        scene.fields.push_back(scene::parse_field(TableReader(t, path, "[[field]] #" + std::to_string(i), scene::field_keys()), path, i));
    });
    top.finish();
    scene::check_field_names(scene);
    return scene;
}

SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
    return load_scene_file(path, overrides, SceneExtension{});
}

SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides, const SceneExtension& extension) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path}, "cannot open scene file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (16u << 20)) throw Error(SourceLoc{path}, "scene file is larger than 16 MiB");
    return parse_scene(text.str(), path, overrides, extension);
}

}  // namespace voxray
