// The [mill] and [[tool]] tables of a mill scene: see voxray/mill/simulate/mill_job.h.
#include "voxray/mill/simulate/mill_job.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "voxray/scene/scene_extension.h"
#include "voxray/scene/toml_reader.h"

namespace voxray::mill {

using scene::TableReader;

namespace {

std::string resolve(const std::string& scene_path, const std::string& file) {
    namespace fs = std::filesystem;
    if (fs::path(file).is_absolute() || scene_path.empty() || scene_path.front() == '<') return file;
    return (fs::path(scene_path).parent_path() / file).lexically_normal().string();
}

StockDesc parse_stock(TableReader r) {
    StockDesc s;
    s.loc = r.loc();
    const toml::table* box = r.subtable("box");
    const toml::table* cyl = r.subtable("cylinder");
    const std::optional<std::string> object = r.string("object");
    if (int(bool(box)) + int(bool(cyl)) + int(bool(object)) != 1)
        r.fail(box && cyl ? "cylinder" : object ? "object" : "box",
               "give one of box = { min = [x, y, z], max = [x, y, z] }, cylinder = { base = [x, y, z], radius = R, "
               "height = H } and object = \"name\" (a closed [[mesh]] or [[csg]] of the scene)");
    if (object) {
        s.shape = StockShape::object;
        s.object = *object;
    } else if (box) {
        TableReader b(*box, r.file(), "[mill.stock] box", {"min", "max"});
        auto lo = b.vec3("min"), hi = b.vec3("max");
        if (!lo || !hi) b.fail(lo ? "max" : "min", "is required");
        if (!(lo->x < hi->x && lo->y < hi->y && lo->z < hi->z)) b.fail("max", "must exceed min on every axis");
        s.shape = StockShape::box;
        s.lo = *lo;
        s.hi = *hi;
        b.finish();
    } else {
        TableReader c(*cyl, r.file(), "[mill.stock] cylinder", {"base", "radius", "height"});
        auto base = c.vec3("base");
        auto radius = c.number("radius", 1e-6), height = c.number("height", 1e-6);
        if (!base || !radius || !height) c.fail(!base ? "base" : !radius ? "radius" : "height", "is required");
        s.shape = StockShape::cylinder;
        s.base = *base;
        s.radius = *radius;
        s.height = *height;
        c.finish();
    }
    r.finish();
    return s;
}

void parse_mill(TableReader r, MillJob& job) {
    auto gcode = r.string("gcode");
    if (!gcode) r.fail("gcode", "is required: the program to simulate, e.g. gcode = \"part.nc\"");
    job.gcode = resolve(job.path, *gcode);
    job.gcode_loc = r.loc("gcode");
    auto part = r.string("part");
    if (!part) r.fail("part", "is required: the name of the [[csg]] or [[mesh]] that is the nominal part");
    job.part = *part;
    job.part_loc = r.loc("part");
    if (auto v = r.number("voxel", 1e-3, 100.0)) job.voxel = *v;
    if (auto v = r.number("allowance", 0.0, 1e3)) job.allowance = *v;
    if (auto v = r.number("tolerance", 1e-6, 1e3)) job.tolerance = *v;
    if (auto v = r.number("chord_tolerance", 1e-6, 10.0)) job.chord_tolerance = *v;
    if (auto v = r.boolean("skip_unsupported")) job.skip_unsupported = *v;
    if (const toml::table* offsets = r.subtable("work_offsets")) {
        std::vector<std::string> names;
        for (int n = 54; n <= 59; ++n) names.push_back("G" + std::to_string(n));
        TableReader o(*offsets, r.file(), "[mill] work_offsets", names);
        for (int n = 54; n <= 59; ++n)
            if (auto v = o.vec3(("G" + std::to_string(n)).c_str())) job.work_offsets[n] = *v;
        o.finish();
    }
    if (auto v = r.vec3("start")) job.start = *v;
    if (auto v = r.choice("colour_by", {"deviation", "tool", "operation"})) job.colour_by = *v;
    const toml::table* stock = r.subtable("stock");
    if (!stock) r.fail("stock", "is required: [mill.stock] with a box or a cylinder");
    job.stock = parse_stock(TableReader(*stock, r.file(), "[mill.stock]", {"box", "cylinder", "object"}));
    r.finish();
}

// The part (and an object stock) must be one of the scene's solids or meshes.
void check_object(const MillJob& job, const std::string& name, const SourceLoc& loc, const char* key) {
    std::vector<std::string> names;
    for (const CsgDesc& c : job.scene.solids) names.push_back(c.name);
    for (const MeshDesc& m : job.scene.meshes) names.push_back(m.name);
    for (const std::string& n : names)
        if (n == name) return;
    const std::string hint = did_you_mean(name, names);
    throw Error(loc, std::string(key) + " = \"" + name + "\": no [[csg]] or [[mesh]] has this name" + (hint.empty() ? "" : "; " + hint));
}

}  // namespace

Vec3d StockDesc::bounds_lo() const {
    return shape == StockShape::box ? lo : base - Vec3d(radius, radius, 0.0);
}
Vec3d StockDesc::bounds_hi() const {
    return shape == StockShape::box ? hi : base + Vec3d(radius, radius, height);
}

MillJob parse_mill_job(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
    MillJob job;
    job.path = path;
    bool have_mill = false;
    SceneExtension ext;
    ext.keys = {"mill", "tool"};
    ext.parse = [&](const toml::table& root, const std::string& file) {
        if (const toml::node* m = root.get("mill")) {
            const toml::table* t = m->as_table();
            if (!t) throw Error(scene::loc_of(*m, file), "mill: expected a [mill] table");
            parse_mill(TableReader(*t, file, "[mill]", {"gcode", "part", "voxel", "allowance", "tolerance", "chord_tolerance",
                                                        "skip_unsupported", "work_offsets", "start", "colour_by", "stock"}),
                       job);
            have_mill = true;
        }
        job.tools = parse_tool_table(root, file);
    };
    job.scene = parse_scene(text, path, overrides, ext);
    if (!have_mill) throw Error(SourceLoc{path, 1, 1}, "a mill scene needs a [mill] table (gcode, part, [mill.stock])");
    check_object(job, job.part, job.part_loc, "[mill] part");
    if (job.stock.shape == StockShape::object) check_object(job, job.stock.object, job.stock.loc, "[mill.stock] object");
    return job;
}

MillJob load_mill_job(const std::string& path, const std::vector<std::string>& overrides) {
    // Read the text once, as the scene loader does (size cap, file name in messages).
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path}, "cannot open mill scene");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (16u << 20)) throw Error(SourceLoc{path}, "scene file is larger than 16 MiB");
    return parse_mill_job(text.str(), path, overrides);
}

}  // namespace voxray::mill
