// TOML scene file -> SceneDesc. One function per section; each declares its keys, so unknown
// keys get a did-you-mean and docs/scene-format.md can be checked against the code.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "overrides.h"
#include "parse_objects.h"
#include "parse_surfaces.h"
#include "voxray/classify/parse_classifiers.h"
#include "voxray/scene/parse_colour.h"
#include "voxray/scene/toml_reader.h"
#include "voxray/post/parse_post.h"
#include "voxray/volume/filters/volume_filters.h"
#include "voxray/volume/parse_sampling.h"
#include "voxray/scene/scene_desc.h"

namespace voxray {

using scene::TableReader;

namespace {

std::vector<std::string> with_keys(std::vector<std::string> keys, const std::vector<std::string>& more) {
    keys.insert(keys.end(), more.begin(), more.end());
    return keys;
}

std::string resolve_path(const std::string& scene_path, const std::string& file) {
    namespace fs = std::filesystem;
    fs::path p(file);
    if (p.is_absolute() || scene_path.empty() || scene_path.front() == '<') return p.string();
    return (fs::path(scene_path).parent_path() / p).lexically_normal().string();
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
        if (auto v = s.choice("sampling", wavelength_sampling_names())) parse_wavelength_sampling(*v, film.spectral.method);
        if (auto v = s.integer("wavelengths", 1, 400)) film.spectral.wavelengths = int(*v);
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


RawLayout parse_raw(TableReader r) {
    RawLayout raw;
    auto dims = r.numbers("dims", 3, 3);
    if (!dims) r.fail("dims", "is required for raw files (e.g. dims = [256, 256, 128])");
    for (int a = 0; a < 3; ++a) {
        double d = (*dims)[a];
        if (d < 1 || d > 1e6 || d != std::floor(d)) r.fail("dims", "must be positive whole numbers");
        raw.dims[a] = int(d);
    }
    auto type = r.string("type");
    if (!type) r.fail("type", "is required for raw files (u8, i8, u16, i16, u32, i32, f32)");
    auto t = parse_voxel_type(*type);
    if (!t) {
        std::vector<std::string> names;
        for (const char* const* n = voxel_type_names(); *n; ++n) names.emplace_back(*n);
        std::string hint = did_you_mean(*type, names);
        r.fail("type", "unknown voxel type \"" + *type + "\"; use u8, i8, u16, i16, u32, i32 or f32" +
                           (hint.empty() ? "" : " (" + hint + ")"));
    }
    raw.type = *t;
    if (auto v = r.vec3("spacing", true)) {
        if (!(v->x > 0 && v->y > 0 && v->z > 0)) r.fail("spacing", "must be positive");
        raw.spacing = *v;
    }
    if (auto v = r.vec3("origin")) raw.origin = *v;
    if (auto v = r.boolean("big_endian")) raw.big_endian = *v;
    if (auto v = r.integer("header_bytes", 0, std::numeric_limits<long long>::max())) raw.header_bytes = uint64_t(*v);
    if (auto v = r.boolean("gzip")) raw.gzip = *v;
    r.finish();
    return raw;
}

PhantomSpec parse_phantom(TableReader r) {
    PhantomSpec spec;
    auto kind = r.choice("kind", phantom_kind_names());
    if (!kind) r.fail("kind", "is required: one of sphere, torus, marschner-lobb, shepp-logan");
    parse_phantom_kind(*kind, spec.kind);
    if (r.has("dims") && r.table().get("dims")->is_integer()) {
        spec.dims = Vec3i(int(*r.integer("dims", 1, 4096)));
    } else if (auto v = r.numbers("dims", 1, 3)) {
        for (double d : *v)
            if (d < 1 || d > 4096 || d != std::floor(d)) r.fail("dims", "must be whole numbers in [1, 4096]");
        spec.dims = v->size() == 1 ? Vec3i(int((*v)[0])) : Vec3i(int((*v)[0]), int((*v)[1]), int((*v)[2]));
        if (v->size() == 2) r.fail("dims", "give one number or three");
    }
    if (auto type = r.string("type")) {
        auto t = parse_voxel_type(*type);
        if (!t) r.fail("type", "unknown voxel type \"" + *type + "\"; use u8, i8, u16, i16, u32, i32 or f32");
        spec.type = *t;
    }
    if (auto v = r.vec3("spacing", true)) {
        if (!(v->x > 0 && v->y > 0 && v->z > 0)) r.fail("spacing", "must be positive");
        spec.spacing = *v;
    }
    if (auto v = r.number("blur", 0.0)) spec.blur_mm = *v;
    if (auto v = r.number("noise", 0.0)) spec.noise = *v;
    if (auto v = r.integer("seed", 0, std::numeric_limits<long long>::max())) spec.seed = uint64_t(*v);
    if (auto v = r.number("background")) spec.background = *v;
    if (auto v = r.number("material")) spec.material = *v;
    r.finish();
    return spec;
}

VoxelizeSource parse_voxelize(TableReader r) {
    VoxelizeSource v;
    v.loc = r.loc();
    auto object = r.string("object");
    if (!object) r.fail("object", "is required: the name of a [[csg]] solid or [[mesh]] to voxelize");
    v.object = *object;
    if (auto s = r.number("spacing", 1e-6)) v.options.spacing = *s;
    if (auto m = r.choice("mode", {"binary", "antialiased", "sdf"})) parse_voxelize_mode(*m, v.options.mode);
    if (auto n = r.integer("supersample", 1, 64)) v.options.supersample = int(*n);
    if (auto n = r.integer("padding", 0, 1000)) v.options.padding = int(*n);
    if (auto n = r.integer("directions", 1, 7)) {
        if (*n % 2 == 0) r.fail("directions", "must be odd (a majority vote)");
        v.options.directions = int(*n);
    }
    r.finish();
    return v;
}

VolumeDesc parse_volume(TableReader r, const std::string& scene_path, int index) {
    VolumeDesc v;
    v.loc = r.loc();
    v.name = r.string("name").value_or("volume" + std::to_string(index));
    auto file = r.string("file");
    const toml::table* phantom = r.subtable("phantom");
    const toml::table* voxelize = r.subtable("voxelize");
    if (int(bool(file)) + int(phantom != nullptr) + int(voxelize != nullptr) > 1)
        r.fail(voxelize ? "voxelize" : "phantom", "give one of file, [volume.phantom] and [volume.voxelize]");
    if (!file && !phantom && !voxelize)
        r.fail("file", "a volume needs a file = \"...\", a [volume.phantom] or a [volume.voxelize] table");
    if (voxelize) v.voxelize = parse_voxelize(TableReader(*voxelize, r.file(), "[volume.voxelize]", {"object", "spacing", "mode", "supersample", "padding", "directions"}));
    if (file) v.file = resolve_path(scene_path, *file);
    if (phantom) v.phantom = parse_phantom(TableReader(*phantom, r.file(), "[volume.phantom]", {"kind", "dims", "type", "spacing", "blur", "noise", "seed", "background", "material"}));
    if (const toml::table* raw = r.subtable("raw"))
        v.raw = parse_raw(TableReader(*raw, r.file(), "[volume.raw]", {"dims", "type", "spacing", "origin", "big_endian", "header_bytes", "gzip"}));
    if (auto t = r.vec3("translate")) v.translate = *t;
    v.sampling = parse_sampling_desc(r);
    v.filters = parse_filters(r);
    if (auto s = r.number("step", 1e-3, 64.0)) v.step = float(*s);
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
    if (const toml::table* t = r.subtable("opacity")) v.opacity = parse_opacity_classifier(*t, r.file());
    if (const toml::table* t = r.subtable("material")) v.material = parse_material_classifier(*t, r.file());
    scene::parse_objects(r, scene_path.empty() || scene_path.front() == '<' ? std::string() : std::filesystem::path(scene_path).parent_path().string(), v);
    r.finish();
    return v;
}

Light parse_light(TableReader r) {
    Light l;
    auto type = r.choice("type", {"directional", "point", "ambient", "headlight"});
    std::string t = type.value_or("directional");
    l.type = t == "point" ? LightType::point : t == "ambient" ? LightType::ambient : LightType::directional;
    l.headlight = t == "headlight";
    if (auto d = r.vec3("direction")) {
        if (glm::length(*d) == 0.0) r.fail("direction", "must not be the zero vector");
        l.direction = Vec3f(glm::normalize(*d));
    }
    if (auto p = r.vec3("position")) l.position = Vec3f(*p);
    if (l.type == LightType::point && !r.has("position")) r.fail("position", "a point light needs a position");
    if (auto c = scene::parse_colour(r, "color", scene::ColourRole::emission)) {
        l.color = c->rgb;
        l.spectrum = c->spectrum;
    }
    if (auto i = r.number("intensity", 0.0)) l.intensity = float(*i);
    r.finish();
    return l;
}

}  // namespace

SceneDesc parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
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
    TableReader top(root, path, "scene", {"film", "camera", "render", "volume", "light", "mesh", "csg", "clip", "post"});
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
                            with_keys({"name", "file", "phantom", "voxelize", "raw", "translate", "step", "jitter", "shading",
                                       "termination", "clip", "opacity", "material"},
                                      with_keys(with_keys(sampling_keys(), filter_keys()), scene::object_volume_keys()))),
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
                                                           {"type", "direction", "position", "color", "intensity"})));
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
    top.finish();
    return scene;
}

SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path}, "cannot open scene file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (16u << 20)) throw Error(SourceLoc{path}, "scene file is larger than 16 MiB");
    return parse_scene(text.str(), path, overrides);
}

}  // namespace voxray
