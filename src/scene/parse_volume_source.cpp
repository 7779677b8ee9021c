// Where a volume's data comes from: see parse_volume_source.h.
#include "parse_volume_source.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "voxray/volume/filters/volume_filters.h"
#include "voxray/volume/parse_sampling.h"

namespace voxray::scene {

namespace {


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

// The data's dependencies as text: what a field derived from it is cached under.
std::string data_key_of(const toml::table& t) {
    std::ostringstream key;
    for (const char* k : {"file", "raw", "series", "dicom_resample", "grid", "phantom", "translate", "filters"})
        if (const toml::node* n = t.get(k)) {
            key << k << '=';
            n->visit([&](const auto& v) { key << toml::toml_formatter(v); });
            key << ';';
        }
    return key.str();
}

}  // namespace

std::string resolve_path(const std::string& scene_path, const std::string& file) {
    namespace fs = std::filesystem;
    fs::path p(file);
    if (p.is_absolute() || scene_path.empty() || scene_path.front() == '<') return p.string();
    return (fs::path(scene_path).parent_path() / p).lexically_normal().string();
}

const std::vector<std::string>& volume_source_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k = {"file", "phantom", "voxelize", "raw", "series", "dicom_resample", "grid", "translate"};
        for (const std::string& s : sampling_keys()) k.push_back(s);
        for (const std::string& s : filter_keys()) k.push_back(s);
        return k;
    }();
    return keys;
}

void parse_volume_source(TableReader& r, const std::string& scene_path, VolumeDesc& v, const char* section) {
    auto file = r.string("file");
    const toml::table* phantom = r.subtable("phantom");
    const toml::table* voxelize = r.subtable("voxelize");
    if (int(bool(file)) + int(phantom != nullptr) + int(voxelize != nullptr) > 1)
        r.fail(voxelize ? "voxelize" : "phantom", std::string("give one of file, [") + section + ".phantom] and [" + section + ".voxelize]");
    if (!file && !phantom && !voxelize)
        r.fail("file", std::string("needs a file = \"...\", a [") + section + ".phantom] or a [" + section + ".voxelize] table");
    if (voxelize) v.voxelize = parse_voxelize(TableReader(*voxelize, r.file(), std::string("[") + section + ".voxelize]", {"object", "spacing", "mode", "supersample", "padding", "directions"}));
    if (file) v.file = resolve_path(scene_path, *file);
    if (auto grid = r.string("grid")) {
        if (!file) r.fail("grid", "names an OpenVDB grid of a file = \"...\"");
        v.grid = *grid;
    }
    if (phantom) v.phantom = parse_phantom(TableReader(*phantom, r.file(), std::string("[") + section + ".phantom]", {"kind", "dims", "type", "spacing", "blur", "noise", "seed", "background", "material"}));
    if (const toml::table* raw = r.subtable("raw"))
        v.raw = parse_raw(TableReader(*raw, r.file(), std::string("[") + section + ".raw]", {"dims", "type", "spacing", "origin", "big_endian", "header_bytes", "gzip"}));
    // DICOM: series = "UID" or series = N (as `voxray info DIR` numbers them).
    if (const toml::node* n = r.table().get("series"); n && n->is_integer()) {
        if (auto i = r.integer("series", 1, 1000000)) v.dicom_series = std::to_string(*i);
    } else if (auto s = r.string("series")) {
        v.dicom_series = *s;
    }
    if (auto b = r.boolean("dicom_resample")) v.dicom_resample = *b;
    if (auto t = r.vec3("translate")) v.translate = *t;
    v.sampling = parse_sampling_desc(r);
    v.filters = parse_filters(r);
    // Voxelized volumes depend on a solid elsewhere in the scene: not cached.
    if (!v.voxelize) v.data_key = (v.file.empty() ? std::string() : "path=" + v.file + ";") + data_key_of(r.table());
}

}  // namespace voxray::scene
