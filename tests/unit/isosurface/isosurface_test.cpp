// extract_isosurface against truth: a blurred sphere phantom (closed, oriented, volume, area
// and radius against the analytic sphere), random noise (every ambiguous face case), a surface
// cut by the grid boundary, a constant volume, and the voxel types.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "voxray/analysis/isosurface.h"
#include "voxray/analysis/iso_field.h"
#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/volume/phantom/analytic_fields.h"
#include "voxray/volume/phantom/phantom.h"
#include "voxray/volume/volume.h"

namespace voxray {
namespace {

constexpr double kRadius = 10.0;

PhantomSpec sphere_spec(VoxelType type, int dims = 48, double material = 1000.0, double background = 0.0) {
    PhantomSpec spec;
    spec.kind = PhantomKind::sphere;
    spec.dims = Vec3i(dims);
    spec.type = type;
    spec.spacing = Vec3d(0.5);
    spec.blur_mm = 0.6;
    spec.background = background;
    spec.material = material;
    spec.radius_mm = kRadius;
    return spec;
}

void expect_watertight(const TriangleMesh& mesh, const char* what) {
    const MeshDiagnostics d = diagnose_mesh(mesh);
    EXPECT_TRUE(d.closed) << what;
    EXPECT_EQ(d.boundary_edges, 0u) << what;
    EXPECT_EQ(d.non_manifold_edges, 0u) << what;
    EXPECT_EQ(d.misoriented_edges, 0u) << what;
    EXPECT_EQ(d.index_degenerate_triangles, 0u) << what;
    EXPECT_GT(d.signed_volume_mm3, 0.0) << what;
}

struct SphereError {
    double volume_rel, area_rel, max_radius_error_mm, rms_radius_error_mm;
};

SphereError measure_sphere(const TriangleMesh& mesh) {
    const MeshDiagnostics d = diagnose_mesh(mesh);
    const double volume = 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius, area = 4.0 * kPi * kRadius * kRadius;
    SphereError e{d.signed_volume_mm3 / volume - 1.0, d.area_mm2 / area - 1.0, 0.0, 0.0};
    for (const Vec3f& p : mesh.positions) {
        const double err = std::fabs(glm::length(Vec3d(p)) - kRadius);
        e.max_radius_error_mm = std::max(e.max_radius_error_mm, err);
        e.rms_radius_error_mm += err * err;
    }
    e.rms_radius_error_mm = std::sqrt(e.rms_radius_error_mm / double(mesh.positions.size()));
    return e;
}

TEST(Isosurface, SphereTrilinear) {
    const Volume v = make_phantom(sphere_spec(VoxelType::u16));
    IsosurfaceOptions o;
    o.iso = 500.0f;  // the blurred edge's midpoint: the sphere's radius
    IsosurfaceStats stats;
    const TriangleMesh mesh = extract_isosurface(v, o, &stats);
    expect_watertight(mesh, "sphere");
    EXPECT_EQ(stats.triangles, mesh.triangles.size());
    EXPECT_EQ(stats.vertices, mesh.positions.size());
    EXPECT_EQ(stats.cap_vertices, 0u);
    // Trilinear is linear along grid edges: the edge crossing already lies on the field.
    EXPECT_LT(stats.max_residual, 0.01);
    const SphereError e = measure_sphere(mesh);
    std::printf("sphere r=%g mm at 0.5 mm, trilinear: %zu triangles, volume %+.3f%%, area %+.3f%%, radius error max %.4f rms %.4f mm\n",
                kRadius, mesh.triangles.size(), 100 * e.volume_rel, 100 * e.area_rel, e.max_radius_error_mm,
                e.rms_radius_error_mm);
    // Chords of a sphere 20 voxels in radius cut a little volume off; MC area runs a little high.
    EXPECT_LT(std::fabs(e.volume_rel), 0.01);
    EXPECT_LT(std::fabs(e.area_rel), 0.02);
    EXPECT_LT(e.max_radius_error_mm, 0.05);
}

TEST(Isosurface, SphereTricubicProjected) {
    const Volume v = make_phantom(sphere_spec(VoxelType::u16));
    IsosurfaceOptions o;
    o.iso = 500.0f;
    o.sampling.reconstruction = Reconstruction::tricubic_bspline;
    o.sampling.prefilter = true;
    IsosurfaceStats stats;
    const TriangleMesh mesh = extract_isosurface(v, o, &stats);
    expect_watertight(mesh, "tricubic sphere");
    EXPECT_GT(stats.projected, stats.vertices * 99 / 100);
    const IsoField field(v, o.sampling, o.iso);
    EXPECT_LE(stats.max_residual, field.tolerance());
    const SphereError e = measure_sphere(mesh);
    std::printf("sphere r=%g mm at 0.5 mm, tricubic projected: volume %+.3f%%, area %+.3f%%, radius error max %.4f rms %.4f mm, "
                "max |value-iso| %.3g\n",
                kRadius, 100 * e.volume_rel, 100 * e.area_rel, e.max_radius_error_mm, e.rms_radius_error_mm, stats.max_residual);
    EXPECT_LT(std::fabs(e.volume_rel), 0.01);
    EXPECT_LT(std::fabs(e.area_rel), 0.02);
    EXPECT_LT(e.max_radius_error_mm, 0.03);
}

TEST(Isosurface, NoProjectionKeepsEdgeCrossings) {
    const Volume v = make_phantom(sphere_spec(VoxelType::u16, 24));
    IsosurfaceOptions o;
    o.iso = 500.0f;
    o.project = false;
    IsosurfaceStats stats;
    const TriangleMesh mesh = extract_isosurface(v, o, &stats);
    EXPECT_EQ(stats.projected, 0u);
    EXPECT_EQ(stats.unprojected, stats.vertices - stats.cap_vertices);
    EXPECT_FALSE(mesh.triangles.empty());
}

// Uniform noise makes every face configuration, the ambiguous ones included, thousands of times.
// This is the test that catches inconsistent topology: deciding a face differently from its
// two cells (tried: flipping the decider for faces on the low side of a cell) leaves boundary
// and non-manifold edges here, while the sphere tests still pass.
// Values uniform in 0..100.
Volume noise_volume(VoxelType type, const Vec3i& dims, const Vec3d& spacing, uint32_t seed) {
    GridGeometry g;
    g.dims = dims;
    g.spacing = spacing;
    Volume v(g, type);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) v.set_value(i, j, k, u(rng));
    v.update_range();
    return v;
}

Volume noise_volume(VoxelType type, int n, uint32_t seed) {
    return noise_volume(type, Vec3i(n, n + 3, n - 2), Vec3d(1.0, 0.7, 1.3), seed);
}

TEST(Isosurface, RandomNoiseIsWatertightAndManifold) {
    for (uint32_t seed = 1; seed <= 3; ++seed) {
        const Volume v = noise_volume(VoxelType::f32, 24, seed);
        IsosurfaceOptions o;
        o.iso = 50.0f;
        const TriangleMesh closed = extract_isosurface(v, o);
        expect_watertight(closed, "noise, closed at the boundary");
        o.close_at_grid_boundary = false;
        const MeshDiagnostics open = diagnose_mesh(extract_isosurface(v, o));
        EXPECT_GT(open.boundary_edges, 0u);  // the surface leaves the grid
        EXPECT_EQ(open.non_manifold_edges, 0u);
        EXPECT_EQ(open.misoriented_edges, 0u);
    }
}

// The walker visits only the edges and cells the surface crosses, found from sign bits 64
// points to a word: rows of 2..130 points (inside one word, at a word's end, across words).
// Truth counted here by brute force over the grid: every edge whose ends lie on different sides
// of the iso value has exactly one vertex on it (open surface, unprojected, unit spacing, so a
// vertex on an edge has two integral coordinates; centre vertices of unfannable loops do not).
TEST(Isosurface, OneVertexOnEveryCrossedEdgeAtAnyRowWidth) {
    for (int nx : {2, 3, 63, 64, 65, 66, 127, 130}) {
        const Volume v = noise_volume(VoxelType::f32, Vec3i(nx, 7, 5), Vec3d(1.0), uint32_t(nx));
        const Vec3i dims = v.dims();
        IsosurfaceOptions o;
        o.iso = 50.0f;
        o.project = false;
        o.close_at_grid_boundary = false;
        const TriangleMesh mesh = extract_isosurface(v, o);
        size_t crossed = 0;
        const float* d = v.data<float>();
        auto at = [&](int i, int j, int k) { return d[(size_t(k) * dims.y + j) * dims.x + i] > 50.f; };
        for (int k = 0; k < dims.z; ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    crossed += i + 1 < dims.x && at(i, j, k) != at(i + 1, j, k);
                    crossed += j + 1 < dims.y && at(i, j, k) != at(i, j + 1, k);
                    crossed += k + 1 < dims.z && at(i, j, k) != at(i, j, k + 1);
                }
        size_t on_edges = 0;
        for (const Vec3f& p : mesh.positions) {
            const int integral = (p.x == std::round(p.x)) + (p.y == std::round(p.y)) + (p.z == std::round(p.z));
            on_edges += integral >= 2;
        }
        EXPECT_EQ(on_edges, crossed) << nx << " points per row";
        const MeshDiagnostics diag = diagnose_mesh(mesh);
        EXPECT_EQ(diag.non_manifold_edges, 0u) << nx << " points per row";
        EXPECT_GT(crossed, 0u);
    }
}

TEST(Isosurface, IntegerNoiseWithValuesAtIso) {
    // u8 noise in 0..100 hits iso = 50 exactly at about 1 % of the voxels.
    const Volume v = noise_volume(VoxelType::u8, 20, 9);
    IsosurfaceOptions o;
    o.iso = 50.0f;
    expect_watertight(extract_isosurface(v, o), "u8 noise with corners at iso");
}

TEST(Isosurface, SurfaceCutByTheGridIsClosedWithCaps) {
    PhantomSpec spec = sphere_spec(VoxelType::u16);
    spec.dims = Vec3i(48, 48, 20);  // half extents 11.75 and 4.75 mm: the sphere sticks out at top and bottom
    const Volume v = make_phantom(spec);
    IsosurfaceOptions o;
    o.iso = 500.0f;
    IsosurfaceStats stats;
    const TriangleMesh capped = extract_isosurface(v, o, &stats);
    expect_watertight(capped, "capped sphere");
    EXPECT_GT(stats.cap_vertices, 0u);
    o.close_at_grid_boundary = false;
    const MeshDiagnostics open = diagnose_mesh(extract_isosurface(v, o));
    EXPECT_FALSE(open.closed);
    EXPECT_EQ(open.holes, 2u);
    EXPECT_EQ(open.non_manifold_edges, 0u);
}

TEST(Isosurface, ConstantVolumeIsEmpty) {
    GridGeometry g;
    g.dims = Vec3i(8);
    Volume v(g, VoxelType::u8);
    IsosurfaceOptions o;
    o.iso = 10.0f;
    EXPECT_TRUE(extract_isosurface(v, o).triangles.empty());
    o.iso = -1.0f;  // everything is material: closed at the boundary this is a box
    const TriangleMesh box = extract_isosurface(v, o);
    expect_watertight(box, "all-material volume");
    o.close_at_grid_boundary = false;
    EXPECT_TRUE(extract_isosurface(v, o).triangles.empty());
}

TEST(Isosurface, VoxelTypes) {
    struct Case { VoxelType type; double background, material; };
    for (const Case& c : {Case{VoxelType::u8, 0, 255}, Case{VoxelType::i16, -1000, 1000}, Case{VoxelType::u16, 0, 4000},
                          Case{VoxelType::f32, -1, 1}}) {
        const Volume v = make_phantom(sphere_spec(c.type, 40, c.material, c.background));
        IsosurfaceOptions o;
        o.iso = float(0.5 * (c.background + c.material));
        const TriangleMesh mesh = extract_isosurface(v, o);
        expect_watertight(mesh, voxel_type_name(c.type));
        const SphereError e = measure_sphere(mesh);
        EXPECT_LT(std::fabs(e.volume_rel), 0.02) << voxel_type_name(c.type);
    }
}

TEST(Isosurface, ResultDoesNotDependOnChunking) {
    // Two grids that differ only in slab count split into chunks differently; both must be
    // closed (the shared layers between chunks are stitched, not duplicated).
    for (int n : {37, 130}) {
        const Volume v = make_phantom(sphere_spec(VoxelType::u8, n, 255));
        IsosurfaceOptions o;
        o.iso = 127.5f;
        expect_watertight(extract_isosurface(v, o), "chunked sphere");
    }
}

// A sphere sampled from the analytic field on a rotated, mirrored (det < 0), anisotropic grid:
// the mesh is in world millimetres and still outward-oriented.
TEST(Isosurface, RotatedMirroredAnisotropicGrid) {
    GridGeometry g;
    g.dims = Vec3i(44, 36, 30);
    g.spacing = Vec3d(0.55, 0.7, 0.85);
    const double c = std::cos(0.5), s = std::sin(0.5);
    g.direction = Mat3d(Vec3d(c, s, 0), Vec3d(-s, c, 0), Vec3d(0, 0, -1));  // k axis flipped
    g.origin = -(g.direction * (g.spacing * Vec3d(g.dims - 1) * 0.5)) + Vec3d(0.3, -0.2, 0.1);
    Volume v(g, VoxelType::f32);
    const Vec3d centre(0.3, -0.2, 0.1);
    EdgeParams edge;
    edge.blur_mm = 0.7;
    edge.material = 1000;
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i)
                v.data<float>()[v.index(i, j, k)] =
                    float(sphere_field(g.world_from_index(Vec3d(i, j, k)) - centre, 8.0, edge).value);
    v.update_range();
    IsosurfaceOptions o;
    o.iso = 500.0f;
    o.sampling.reconstruction = Reconstruction::tricubic_bspline;
    o.sampling.prefilter = true;
    const TriangleMesh mesh = extract_isosurface(v, o);
    expect_watertight(mesh, "rotated mirrored grid");
    const MeshDiagnostics d = diagnose_mesh(mesh);
    EXPECT_NEAR(d.signed_volume_mm3 / (4.0 / 3.0 * kPi * 512.0), 1.0, 0.01);
    for (const Vec3f& p : mesh.positions) ASSERT_NEAR(glm::length(Vec3d(p) - centre), 8.0, 0.02);
}

// The speed figure on a 512^3 u16 sphere phantom (printed, not asserted). The phantom itself
// takes longer to make than to mesh; diagnose_mesh runs on the smaller spheres above.
TEST(Isosurface, Speed512Sphere) {
    PhantomSpec spec;
    spec.kind = PhantomKind::sphere;
    spec.dims = Vec3i(512);
    spec.type = VoxelType::u16;
    spec.blur_mm = 1.0;
    spec.material = 1000;
    const auto t0 = std::chrono::steady_clock::now();
    const Volume v = make_phantom(spec);
    const double make_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    IsosurfaceOptions o;
    o.iso = 500.0f;
    IsosurfaceStats stats;
    const TriangleMesh mesh = extract_isosurface(v, o, &stats);
    std::printf("512^3 u16 sphere (made in %.1f s), iso %g: %zu triangles, %zu vertices, extract %.2f s, project %.2f s\n",
                make_seconds, o.iso, stats.triangles, stats.vertices, stats.seconds_extract, stats.seconds_project);
    EXPECT_GT(mesh.triangles.size(), 1000000u);
}

}  // namespace
}  // namespace voxray
