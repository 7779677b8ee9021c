// What is wrong with a triangle mesh, in numbers: welding with a tolerance (the readers merge only
// bit-identical points), degenerate and duplicate triangles, holes, non-manifold and misoriented
// edges, components, and whether the surface is closed -- so a signed volume means something.
// `voxray info MESH` prints this; tests compare it with hand-built and real meshes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "voxray/mesh/triangle_mesh.h"

namespace voxray {

struct MeshDiagnostics {
    size_t triangles = 0;
    size_t input_vertices = 0;      // mesh.positions.size()
    size_t welded_vertices = 0;     // distinct points after welding, among those triangles use
    size_t unused_vertices = 0;     // positions no triangle refers to
    size_t non_finite_vertices = 0; // NaN or infinite coordinates (left out of bounds and welding)
    float weld_tolerance_mm = 0;    // points closer than this are one vertex
    bool weld_tolerance_default = false;  // 1e-5 x the bounding-box diagonal
    Bounds3f bounds;                // of the finite positions

    // Degenerate triangles. Index-degenerate: two corners weld to one vertex. Zero-area: the
    // others whose height over their longest edge is at most the weld tolerance, i.e. area <=
    // 0.5 x longest edge x tolerance (a sliver or collinear corners).
    size_t index_degenerate_triangles = 0;
    size_t zero_area_triangles = 0;
    size_t duplicate_triangles = 0;  // beyond the first with the same welded corners, either orientation

    // Edges of the non-degenerate triangles, after welding.
    size_t edges = 0;
    size_t boundary_edges = 0;      // used by one triangle
    size_t holes = 0;               // connected loops of boundary edges
    size_t non_manifold_edges = 0;  // used by more than two
    size_t misoriented_edges = 0;   // directed edges (u -> v) run along by more than one triangle;
                                    // a non-manifold edge can count twice, once per direction
    size_t components = 0;          // edge-connected pieces (welded vertices shared)

    bool closed = false;            // triangles, no boundary and no non-manifold edge
    double signed_volume_mm3 = 0;   // divergence theorem; meaningful only when closed and oriented
    double area_mm2 = 0;

    std::vector<std::string> problems;  // human-readable, most serious first; empty for a clean solid
};

// 1e-5 x the diagonal of the finite positions' bounding box (0 for an empty or one-point mesh).
float default_weld_tolerance(const TriangleMesh& mesh);

// weld_tolerance_mm <= 0 (or NaN) takes default_weld_tolerance(mesh).
MeshDiagnostics diagnose_mesh(const TriangleMesh& mesh, float weld_tolerance_mm = 0);

}  // namespace voxray
