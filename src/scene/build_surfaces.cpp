// The scene's meshes and CSG solids -> one SurfaceScene. A mesh file named twice is read and
// built once and instanced twice; CSG mesh operands are read in millimetres (their units
// applied) and traced through their own MeshBvh.
#include "build_surfaces.h"

#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/mesh/read_mesh.h"
#include "voxray/surface/mesh_span_tracer.h"
#include "voxray/voxelize/voxelize.h"

namespace voxray {

namespace {

std::shared_ptr<TriangleMesh> load_mesh(const std::string& file, const std::string& what, const SourceLoc& loc,
                                        std::vector<std::string>& warnings, std::vector<VertexScalar>* scalars = nullptr) {
    try {
        MeshFile f = read_mesh(file);
        if (scalars) *scalars = std::move(f.vertex_scalars);
        for (const std::string& w : f.warnings) warnings.push_back(file + ": " + w);
        if (f.mesh.triangles.empty()) throw Error(SourceLoc{file}, "the mesh has no triangles");
        return std::make_shared<TriangleMesh>(std::move(f.mesh));
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + "\n  (" + what + " at " + loc.str() + ")");
    }
}

Bounds3f transformed_bounds(const Bounds3f& b, const Mat4d& m) {
    Bounds3f out;
    for (int c = 0; c < 8; ++c) {
        const Vec3d p(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
        out.expand(Vec3f(Vec3d(m * glm::dvec4(p, 1.0))));
    }
    return out;
}

// Units of each mesh operand, from the tree's leaves.
void collect_units(const CsgNode& node, std::vector<double>& units) {
    if (node.is_leaf) {
        if (const auto* ref = std::get_if<CsgMeshRef>(&node.primitive)) {
            if (ref->mesh >= units.size()) units.resize(ref->mesh + 1, 1.0);
            units[ref->mesh] = ref->mm_per_unit;
        }
        return;
    }
    for (const CsgNode& c : node.children) collect_units(c, units);
}

// The scalar a [mesh.color_by] draws, one value per vertex of the mesh: the in-memory one, or the
// file's vertex property of that name.
std::shared_ptr<const std::vector<float>> color_by_scalar(const MeshDesc& m, const TriangleMesh& mesh,
                                                          const std::vector<VertexScalar>& file_scalars) {
    std::shared_ptr<const std::vector<float>> values = m.vertex_scalar;
    if (!values) {
        std::vector<std::string> names;
        for (const VertexScalar& s : file_scalars) {
            if (s.name == m.color_by->scalar) values = std::make_shared<std::vector<float>>(s.values);
            names.push_back(s.name);
        }
        if (!values) {
            const std::string hint = did_you_mean(m.color_by->scalar, names);
            throw Error(m.loc, "mesh '" + m.name + "': color_by scalar '" + m.color_by->scalar + "' is not a vertex property of " +
                                   m.file + (names.empty() ? " (it has none; PLY files carry them)" : hint.empty() ? "" : " (" + hint + ")"));
        }
    }
    if (values->size() != mesh.positions.size())
        throw Error(m.loc, "mesh '" + m.name + "': " + std::to_string(values->size()) + " values of '" + m.color_by->scalar +
                               "' for " + std::to_string(mesh.positions.size()) + " vertices");
    return values;
}

}  // namespace

std::shared_ptr<const CsgSolid> build_csg_solid(const CsgDesc& c, std::vector<std::string>& warnings) {
    std::vector<double> units(c.mesh_files.size(), 1.0);
    collect_units(c.tree, units);
    auto tracer = std::make_shared<MeshOperandTracer>();
    for (size_t i = 0; i < c.mesh_files.size(); ++i) {
        std::shared_ptr<TriangleMesh> mesh =
            load_mesh(c.mesh_files[i], "mesh operand of CSG solid '" + c.name + "'", c.loc, warnings);
        if (units[i] != 1.0)
            for (Vec3f& p : mesh->positions) p *= float(units[i]);
        // A CSG operand needs an inside: say which operand is not a clean solid and how. It is
        // traced anyway (spans from winding, see MeshOperandTracer), never rejected.
        const MeshDiagnostics diag = diagnose_mesh(*mesh);
        if (!diag.closed || diag.misoriented_edges || diag.non_finite_vertices || diag.signed_volume_mm3 < 0) {
            std::string w = "CSG solid '" + c.name + "' (" + c.loc.str() + "): mesh operand " + std::to_string(i + 1) +
                            " (" + c.mesh_files[i] + ") is " + (diag.closed ? "closed but" : "not closed:");
            for (size_t k = 0; k < diag.problems.size(); ++k) w += (k ? "; " : " ") + diag.problems[k];
            warnings.push_back(w + "; traced anyway (hits paired by winding where they nest, by parity elsewhere)");
        }
        tracer->add(std::make_shared<MeshBvh>(std::move(mesh)));
    }
    auto solid = std::make_shared<CsgSolid>(c.tree, tracer.get());
    // The solid keeps a raw pointer to its tracer: tie their lifetimes together.
    return std::shared_ptr<const CsgSolid>(solid.get(), [solid, tracer](const CsgSolid*) {});
}

std::shared_ptr<TriangleMesh> scene_mesh_in_world(const MeshDesc& m, std::vector<std::string>& warnings) {
    // Where it is drawn: units and transform applied to a copy of the vertices.
    std::shared_ptr<TriangleMesh> mesh =
        m.mesh ? std::make_shared<TriangleMesh>(*m.mesh) : load_mesh(m.file, "mesh '" + m.name + "'", m.loc, warnings);
    const Mat4d world = m.world_from_object * glm::scale(Mat4d(1.0), Vec3d(m.mm_per_unit));
    for (Vec3f& p : mesh->positions) p = Vec3f(Vec3d(world * glm::dvec4(Vec3d(p), 1.0)));
    return mesh;
}

Volume voxelize_scene_object(const SceneDesc& desc, const VoxelizeSource& source, std::vector<std::string>& warnings) {
    std::vector<std::string> names;
    for (const CsgDesc& c : desc.solids) {
        if (c.name == source.object) return voxelize_csg(*build_csg_solid(c, warnings), source.options);
        names.push_back(c.name);
    }
    for (const MeshDesc& m : desc.meshes) {
        if (m.name != source.object) {
            names.push_back(m.name);
            continue;
        }
        return voxelize_mesh(MeshBvh(scene_mesh_in_world(m, warnings)), source.options);
    }
    const std::string hint = did_you_mean(source.object, names);
    throw Error(source.loc, "[volume.voxelize] object '" + source.object + "' is not a [[csg]] or [[mesh]] name of this scene" +
                                (hint.empty() ? "" : " (" + hint + ")"));
}

SurfaceScene build_surfaces(const SceneDesc& desc, uint32_t first_object_id, std::vector<std::string>& warnings,
                            const FilmColourTransform& to_film) {
    std::vector<SurfaceObject> objects;
    std::map<std::string, std::shared_ptr<const MeshBvh>> built;  // by file: instanced, not rebuilt
    std::map<std::string, std::vector<VertexScalar>> scalars;     // the files' vertex properties
    uint32_t id = first_object_id;
    // What meshes and solids share: a name, a material, whether scene clips cut it, an id.
    auto surface_object = [&id, &to_film](const auto& d) {
        SurfaceObject o;
        o.name = d.name;
        o.material = d.material;
        o.material.color = to_film(d.material.color, d.color_spectrum != nullptr);
        o.color_spectrum = d.color_spectrum;
        o.clip = d.clip;
        o.object_id = id++;
        return o;
    };
    for (const MeshDesc& m : desc.meshes) {
        std::shared_ptr<const MeshBvh> bvh;
        if (m.mesh) {
            bvh = std::make_shared<MeshBvh>(m.mesh);
        } else {
            std::shared_ptr<const MeshBvh>& cached = built[m.file];
            if (!cached)
                cached = std::make_shared<MeshBvh>(load_mesh(m.file, "mesh '" + m.name + "'", m.loc, warnings, &scalars[m.file]));
            bvh = cached;
        }
        SurfaceObject o = surface_object(m);
        o.mesh = bvh;
        if (m.color_by) {
            o.vertex_scalar = color_by_scalar(m, bvh->mesh(), m.mesh ? std::vector<VertexScalar>{} : scalars[m.file]);
            o.color_by = *m.color_by;
            o.color_by.to_film = to_film.from_rec709;  // the maps are defined in Rec.709
        }
        o.world_from_object = m.world_from_object * glm::scale(Mat4d(1.0), Vec3d(m.mm_per_unit));
        o.bounds = transformed_bounds(bvh->bounds(), o.world_from_object);
        objects.push_back(std::move(o));
    }
    for (const CsgDesc& c : desc.solids) {
        const std::shared_ptr<const CsgSolid> solid = build_csg_solid(c, warnings);
        SurfaceObject o = surface_object(c);
        o.solid = solid;
        o.bounds = solid->bounds();
        objects.push_back(std::move(o));
    }
    return SurfaceScene(std::move(objects), desc.clips);
}

}  // namespace voxray
