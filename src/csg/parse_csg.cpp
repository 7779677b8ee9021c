// [csg.tree] -> CsgNode. The node's kind (op, primitive or mesh) decides which keys it may
// hold, so a did-you-mean names keys of that kind only. Value checks are the primitives' own
// (primitives/*.cpp validate), reported at the offending key.
#include "voxray/csg/parse_csg.h"

#include "primitives/primitive.h"
#include "voxray/scene/parse_transform.h"
#include "voxray/scene/toml_reader.h"

namespace voxray {

namespace scene {
// src/scene/parse_surfaces.cpp: `file` relative to the scene file's folder.
std::string resolve_scene_path(const std::string& scene_dir, const std::string& file);
}  // namespace scene

using scene::TableReader;

namespace {

std::vector<std::string> keys(std::vector<std::string> own) {
    own.insert(own.end(), scene::kTransformKeys.begin(), scene::kTransformKeys.end());
    return own;
}

Vec3f required_vec3(TableReader& r, const char* key, const char* example) {
    auto v = r.vec3(key);
    if (!v) r.fail(key, std::string("is required: e.g. ") + key + " = " + example);
    return Vec3f(*v);
}

float required_number(TableReader& r, const char* key, const char* example) {
    auto v = r.number(key);
    if (!v) r.fail(key, std::string("is required: e.g. ") + key + " = " + example);
    return float(*v);
}

template <class P>
P checked(TableReader& r, P p) {
    if (auto bad = csg::validate(p)) r.fail(bad->key, bad->message);
    return p;
}

CsgPrimitive parse_primitive(TableReader& r, const std::string& kind) {
    if (kind == "sphere") {
        CsgSphere p;
        p.center = Vec3f(r.vec3("center").value_or(Vec3d(0.0)));
        p.radius = required_number(r, "radius", "1");
        return checked(r, p);
    }
    if (kind == "box") {
        CsgBox p;
        p.lo = required_vec3(r, "min", "[-1, -1, -1]");
        p.hi = required_vec3(r, "max", "[1, 1, 1]");
        return checked(r, p);
    }
    if (kind == "cylinder") {
        CsgCylinder p;
        p.p0 = required_vec3(r, "p0", "[0, 0, 0]");
        p.p1 = required_vec3(r, "p1", "[0, 0, 1]");
        p.radius = required_number(r, "radius", "1");
        return checked(r, p);
    }
    if (kind == "cone") {
        CsgCone p;
        p.p0 = required_vec3(r, "p0", "[0, 0, 0]");
        p.p1 = required_vec3(r, "p1", "[0, 0, 1]");
        p.r0 = required_number(r, "r0", "1");
        p.r1 = required_number(r, "r1", "0");
        return checked(r, p);
    }
    if (kind == "torus") {
        CsgTorus p;
        p.center = Vec3f(r.vec3("center").value_or(Vec3d(0.0)));
        p.axis = Vec3f(r.vec3("axis").value_or(Vec3d(0.0, 0.0, 1.0)));
        p.major = required_number(r, "major", "2");
        p.minor = required_number(r, "minor", "0.5");
        p = checked(r, p);
        p.axis = glm::normalize(p.axis);
        return p;
    }
    CsgHalfSpace p;  // "half-space"
    p.point = Vec3f(r.vec3("point").value_or(Vec3d(0.0)));
    p.normal = required_vec3(r, "normal", "[0, 0, 1]");
    p = checked(r, p);
    p.normal = glm::normalize(p.normal);
    return p;
}

const std::vector<std::string>& primitive_keys(const std::string& kind) {
    static const std::vector<std::string> sphere = keys({"primitive", "center", "radius"});
    static const std::vector<std::string> box = keys({"primitive", "min", "max"});
    static const std::vector<std::string> cylinder = keys({"primitive", "p0", "p1", "radius"});
    static const std::vector<std::string> cone = keys({"primitive", "p0", "p1", "r0", "r1"});
    static const std::vector<std::string> torus = keys({"primitive", "center", "axis", "major", "minor"});
    static const std::vector<std::string> half_space = keys({"primitive", "point", "normal"});
    if (kind == "sphere") return sphere;
    if (kind == "box") return box;
    if (kind == "cylinder") return cylinder;
    if (kind == "cone") return cone;
    if (kind == "torus") return torus;
    return half_space;
}

CsgNode parse_node(const toml::table& t, const std::string& file, const std::string& where,
                   const std::string& scene_dir, std::vector<std::string>& mesh_files) {
    CsgNode n;
    n.loc = scene::loc_of(t, file);
    TableReader probe(t, file, where, {});
    const int kinds = int(probe.has("op")) + int(probe.has("primitive")) + int(probe.has("mesh"));
    if (kinds == 0)
        throw Error(n.loc, where + ": needs one of op = \"union\" | \"intersection\" | \"difference\", "
                                   "primitive = \"sphere\" | \"box\" | ..., or mesh = \"file.stl\"");
    if (kinds > 1) {
        const char* second = probe.has("op") && probe.has("primitive") ? "primitive" : "mesh";
        probe.fail(second, "a node is one of op, primitive or mesh, not several");
    }
    std::optional<TableReader> reader;
    if (probe.has("op")) {
        reader.emplace(t, file, where, keys({"op", "children"}));
        TableReader& r = *reader;
        r.finish();
        const std::string op = *r.choice("op", {"union", "intersection", "difference"});
        n.is_leaf = false;
        n.op = op == "union" ? CsgOp::union_ : op == "intersection" ? CsgOp::intersection : CsgOp::difference;
        const toml::array* children = r.array("children");
        if (!children) r.fail("children", "is required: e.g. children = [{primitive = \"box\", ...}, {...}]");
        if (children->size() < 2)
            r.fail("children", "needs at least 2 nodes, got " + std::to_string(children->size()));
        int i = 0;
        for (const toml::node& c : *children) {
            const std::string child_where = where + " children[" + std::to_string(i++) + "]";
            const toml::table* ct = c.as_table();
            if (!ct)
                throw Error(scene::loc_of(c, file),
                            child_where + ": expected a table {...}, got " + scene::toml_type_name(c));
            n.children.push_back(parse_node(*ct, file, child_where, scene_dir, mesh_files));
        }
    } else if (probe.has("primitive")) {
        const std::string kind =
            *probe.choice("primitive", {"sphere", "box", "cylinder", "cone", "torus", "half-space"});
        reader.emplace(t, file, where + " (" + kind + ")", primitive_keys(kind));
        reader->finish();
        n.primitive = parse_primitive(*reader, kind);
    } else {
        reader.emplace(t, file, where + " (mesh)", keys({"mesh", "units"}));
        TableReader& r = *reader;
        r.finish();
        CsgMeshRef m;
        m.file = scene::resolve_scene_path(scene_dir, *r.string("mesh"));
        m.mm_per_unit = scene::parse_units(r);
        m.mesh = uint32_t(mesh_files.size());
        mesh_files.push_back(m.file);
        n.primitive = m;
    }
    if (auto m = scene::parse_transform(*reader)) {
        n.has_transform = true;
        n.world_from_object = *m;
    }
    return n;
}

}  // namespace

CsgNode parse_csg_node(const toml::table& t, const std::string& file, const std::string& scene_dir,
                       std::vector<std::string>& mesh_files) {
    return parse_node(t, file, "[csg.tree]", scene_dir, mesh_files);
}

}  // namespace voxray
