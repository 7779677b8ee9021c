// Voxelization against closed form: spheres (icosphere mesh and CSG sphere) for volume, surface
// area, signed distance and iso-surface radius; a box for world placement through NRRD; a broken
// mesh for the majority vote. Every test prints its figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "../surface/test_meshes.h"
#include "voxray/core/error.h"
#include "voxray/csg/csg_solid.h"
#include "voxray/surface/mesh_bvh.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/voxelize/voxelize.h"

namespace voxray {
namespace {

double kSphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

double value_at(const Volume& v, int i, int j, int k) {
    const Vec3i d = v.dims();
    if (i < 0 || j < 0 || k < 0 || i >= d.x || j >= d.y || k >= d.z) return 0.0;
    return v.type() == VoxelType::f32 ? double(v.data<float>()[v.index(i, j, k)]) : v.value(i, j, k);
}

// Trilinear interpolation of the grid at a world point (outside the grid: 0).
double trilinear(const Volume& v, const Vec3d& world) {
    const Vec3d x = v.geometry().index_from_world(world);
    const Vec3d f = glm::floor(x);
    const Vec3d w = x - f;
    const int i = int(f.x), j = int(f.y), k = int(f.z);
    double s = 0.0;
    for (int c = 0; c < 8; ++c) {
        const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
        s += (di ? w.x : 1 - w.x) * (dj ? w.y : 1 - w.y) * (dk ? w.z : 1 - w.z) * value_at(v, i + di, j + dj, k + dk);
    }
    return s;
}

double voxel_sum(const Volume& v) {
    double s = 0.0;
    for (uint64_t i = 0; i < v.voxel_count(); ++i)
        s += v.type() == VoxelType::f32 ? double(v.data<float>()[i]) : double(v.data<uint8_t>()[i]);
    return s;
}

// Surface area from a signed distance field: the smeared delta of the level set,
// A = sum delta_eps(phi) h^3 with delta_eps(phi) = (1 + cos(pi phi / eps)) / (2 eps) for
// |phi| < eps (|grad phi| = 1 for a distance), eps = 1.5 h. O(h^2) for smooth surfaces.
double area_from_sdf(const Volume& sdf) {
    const double h = sdf.geometry().spacing.x, eps = 1.5 * h;
    double a = 0.0;
    for (uint64_t i = 0; i < sdf.voxel_count(); ++i) {
        const double phi = sdf.data<float>()[i];
        if (std::abs(phi) < eps) a += (1.0 + std::cos(kPi * phi / eps)) / (2.0 * eps);
    }
    return a * h * h * h;
}

// Surface area from a coverage field: the total variation, A = sum |grad c| h^3 with central
// differences (coarea formula: for a box-filtered indicator, the integral of |grad c| is the area
// of the smoothed boundary; exact in 1D by telescoping).
double area_from_coverage(const Volume& c) {
    const double h = c.geometry().spacing.x;
    const Vec3i d = c.dims();
    double a = 0.0;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const double gx = value_at(c, i + 1, j, k) - value_at(c, i - 1, j, k);
                const double gy = value_at(c, i, j + 1, k) - value_at(c, i, j - 1, k);
                const double gz = value_at(c, i, j, k + 1) - value_at(c, i, j, k - 1);
                a += std::sqrt(gx * gx + gy * gy + gz * gz) / (2.0 * h);
            }
    return a * h * h * h;
}

// Directions from a Fibonacci sphere: uniform and deterministic.
std::vector<Vec3d> sphere_directions(int n) {
    std::vector<Vec3d> out;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
        out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return out;
}

// Radius of the 0.5 iso-surface of a coverage field along direction d from c, by bisection of
// the trilinear interpolant in [lo, hi].
double iso_radius(const Volume& cov, const Vec3d& c, const Vec3d& d, double lo, double hi) {
    for (int it = 0; it < 50; ++it) {
        const double m = 0.5 * (lo + hi);
        (trilinear(cov, c + m * d) >= 0.5 ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
}

CsgNode csg_sphere(const Vec3f& c, float r) {
    CsgNode node;
    node.primitive = CsgSphere{c, r};
    return node;
}

// ---------------------------------------------------------------------------------------------

TEST(VoxelizeGrid, CentredPaddedAndMemoryCheckedBeforeAllocating) {
    VoxelizeOptions o;
    o.spacing = 0.5;
    o.padding = 2;
    Bounds3f b;
    b.expand(Vec3f(0.f, 0.f, 0.f));
    b.expand(Vec3f(4.f, 4.3f, 1.f));
    const GridGeometry g = voxelize_grid(b, o);
    EXPECT_EQ(g.dims, Vec3i(8 + 2 + 4, 8 + 2 + 4, 2 + 2 + 4));  // floor(ext / h) + 2 + 2 padding
    // Centred on the bounds; the first centre is the origin (DESIGN convention).
    const Vec3d centre = g.world_from_index(0.5 * (Vec3d(g.dims) - 1.0));
    EXPECT_NEAR(centre.x, 2.0, 1e-9);
    EXPECT_NEAR(centre.y, 2.15, 1e-6);
    EXPECT_NEAR(g.origin.x, 2.0 - 6.5 * 0.5, 1e-9);
    // A face whose extent is a multiple of h lies half a voxel from the nearest centres.
    const double x_face = g.index_from_world(Vec3d(4.0, 0, 0)).x;
    EXPECT_NEAR(x_face - std::floor(x_face), 0.5, 1e-9);

    o.max_memory_bytes = 1000;
    EXPECT_THROW(voxelize_grid(b, o), Error);
    o.max_memory_bytes = uint64_t(1) << 40;
    o.spacing = 1e-7;  // 4e7 voxels per axis: refused before any allocation
    EXPECT_THROW(voxelize_grid(b, o), Error);
    o.spacing = 0.5;
    o.directions = 2;
    EXPECT_THROW(voxelize_grid(b, o), Error);
    EXPECT_THROW(voxelize_grid(Bounds3f{}, VoxelizeOptions{}), Error);
}

TEST(VoxelizeMesh, SphereVolumeBinaryAndAntialiased) {
    const float r = 10.f;
    const Vec3f c(1.3f, -0.4f, 2.7f);  // off the lattice
    auto mesh = test::icosphere_mesh(c, r, 5);
    const double chord = test::chord_error(*mesh, c, r);
    MeshBvh bvh(mesh);
    for (double h : {1.0, 0.5}) {
        VoxelizeOptions o;
        o.spacing = h;
        VoxelizeStats bs, as;
        const Volume bin = voxelize_mesh(bvh, o, &bs);
        o.mode = VoxelizeMode::antialiased;
        const Volume aa = voxelize_mesh(bvh, o, &as);
        const double v = kSphereVolume(r);
        const double chord_volume = 4.0 * kPi * r * r * chord;  // what the flat triangles cut off
        const double err_bin = std::abs(voxel_sum(bin) * h * h * h - v) / v;
        const double err_aa = std::abs(voxel_sum(aa) * h * h * h - v) / v;
        std::printf("sphere r=%g h=%g (r/h=%g): binary volume error %.4f%%, antialiased %.4f%% (chord %.4f mm = %.4f%%), "
                    "%d^3 grid, %llu rays, %.2fs + %.2fs\n",
                    r, h, r / h, 100 * err_bin, 100 * err_aa, chord, 100 * chord_volume / v, bin.dims().x,
                    (unsigned long long)as.rays, bs.seconds, as.seconds);
        EXPECT_NEAR(bs.inside_volume_mm3, voxel_sum(bin) * h * h * h, 1e-6);
        // Binary: counting centres in a ball errs by O((h/r)^1.5) relatively (lattice points in a
        // ball); bound 2 (h/r)^1.5 (6.3% at r/h = 10), plus the chord loss.
        EXPECT_LT(err_bin, 2.0 * std::pow(h / r, 1.5) + chord_volume / v);
        // Anti-aliased: exact along rows, 4x4 sub-rows across: within the chord loss + 0.2%.
        EXPECT_LT(err_aa, chord_volume / v + 0.002);
        EXPECT_LT(err_aa, err_bin);
    }
}

TEST(VoxelizeMesh, SphereSurfaceAreaAndSignedDistance) {
    const float r = 10.f;
    const Vec3f c(0.3f, 0.2f, -0.1f);
    auto mesh = test::icosphere_mesh(c, r, 5);
    const double chord = test::chord_error(*mesh, c, r);
    MeshBvh bvh(mesh);
    VoxelizeOptions o;
    o.spacing = 1.0;
    o.mode = VoxelizeMode::sdf;
    o.sdf_band = 3.f;
    const Volume sdf = voxelize_mesh(bvh, o);
    EXPECT_NE(sdf.metadata.at("content").find("negative inside"), std::string::npos);
    double max_err = 0.0;
    for (int k = 0; k < sdf.dims().z; ++k)
        for (int j = 0; j < sdf.dims().y; ++j)
            for (int i = 0; i < sdf.dims().x; ++i) {
                const Vec3d p = sdf.geometry().world_from_index(Vec3d(i, j, k));
                const double truth = std::clamp(glm::length(p - Vec3d(c)) - double(r), -3.0, 3.0);
                max_err = std::max(max_err, std::abs(double(sdf.data<float>()[sdf.index(i, j, k)]) - truth));
            }
    const double area = 4.0 * kPi * r * r;
    const double a_sdf = area_from_sdf(sdf);
    o.mode = VoxelizeMode::antialiased;
    const double a_cov = area_from_coverage(voxelize_mesh(bvh, o));
    std::printf("sphere r=%g h=1: sdf max |error| %.5f mm (chord %.5f mm); area from sdf %.3f%%, from coverage "
                "gradient %.3f%% (truth %.2f mm^2)\n",
                r, max_err, chord, 100 * (a_sdf - area) / area, 100 * (a_cov - area) / area, area);
    EXPECT_LT(max_err, chord + 1e-3);
    EXPECT_NEAR(a_sdf, area, 0.01 * area);  // smeared delta, eps = 1.5 h: 1% at r/h = 10
    EXPECT_NEAR(a_cov, area, 0.05 * area);  // total variation of coverage: 5% at r/h = 10
}

// One flipped and one missing triangle: the rows through the hole pair wrongly, but the majority
// of three directions out-votes them; a single direction does not.
TEST(VoxelizeMesh, MajorityVoteSurvivesFlippedAndMissingTriangles) {
    const float r = 10.f;
    const Vec3f c(0.2f, 0.1f, 0.3f);
    auto good = test::icosphere_mesh(c, r, 3);  // 1280 triangles of ~1 mm^2
    auto bad = std::make_shared<TriangleMesh>(*good);
    // Remove the triangle facing +x most directly (so x rows go through the hole); flip another.
    size_t hole = 0, flip = 0;
    float best = -1.f, best_flip = -1.f;
    for (size_t t = 0; t < bad->triangles.size(); ++t) {
        const Triangle& tri = bad->triangles[t];
        const Vec3f m = (bad->positions[tri.x] + bad->positions[tri.y] + bad->positions[tri.z]) / 3.f - c;
        const Vec3f n = glm::normalize(m);
        if (n.x > best) best = n.x, hole = t;
        if (n.y > best_flip) best_flip = n.y, flip = t;
    }
    std::swap(bad->triangles[flip].y, bad->triangles[flip].z);
    bad->triangles.erase(bad->triangles.begin() + long(hole));

    MeshBvh good_bvh(good), bad_bvh(bad);
    VoxelizeOptions o;
    o.spacing = 0.5;
    const Volume truth = voxelize_mesh(good_bvh, o);
    auto wrong_voxels = [&](const Volume& v) {
        uint64_t n = 0;
        for (uint64_t i = 0; i < v.voxel_count(); ++i) n += v.data<uint8_t>()[i] != truth.data<uint8_t>()[i];
        return n;
    };
    VoxelizeStats s3, s1;
    const Volume voted = voxelize_mesh(bad_bvh, o, &s3);
    o.directions = 1;
    const Volume single = voxelize_mesh(bad_bvh, o, &s1);
    o.directions = 5;
    const Volume voted5 = voxelize_mesh(bad_bvh, o);
    const double inside = voxel_sum(truth);
    std::printf("broken sphere: wrong voxels 1 direction %llu (volume %.3f%%), 3 directions %llu (%.3f%%), "
                "5 directions %llu; %llu disputed of %.0f inside\n",
                (unsigned long long)wrong_voxels(single), 100 * voxel_sum(single) / inside,
                (unsigned long long)wrong_voxels(voted), 100 * voxel_sum(voted) / inside,
                (unsigned long long)wrong_voxels(voted5), (unsigned long long)s3.disputed_voxels, inside);
    EXPECT_GE(voxel_sum(voted), 0.995 * inside);
    EXPECT_LE(voxel_sum(voted), 1.005 * inside);
    EXPECT_GT(wrong_voxels(single), 10u);              // the rows through the hole lost their inside
    EXPECT_LT(wrong_voxels(voted) * 10, wrong_voxels(single));
    EXPECT_LT(wrong_voxels(voted5) * 10, wrong_voxels(single));

    // A box missing half a face: every x row through that half breaks, the y and z rows do not.
    auto box = test::box_mesh(Vec3f(-3.f, -2.f, -1.f), Vec3f(3.f, 2.f, 1.f));
    box->triangles.erase(box->triangles.begin() + 2);  // half of the +x face
    MeshBvh box_bvh(box);
    o.directions = 1;
    const double v1 = voxel_sum(voxelize_mesh(box_bvh, o)) * 0.125;
    o.directions = 3;
    const double v3 = voxel_sum(voxelize_mesh(box_bvh, o)) * 0.125;
    std::printf("box missing half a face: volume 1 direction %.2f, 3 directions %.2f mm^3 (truth 48)\n", v1, v3);
    EXPECT_NEAR(v3, 48.0, 1e-9);
    EXPECT_LT(v1, 40.0);
}

TEST(VoxelizeMesh, BoxLandsOnTheBoxInWorldCoordinatesThroughNrrd) {
    const Vec3f lo(10.3f, -22.1f, 5.05f), hi(14.7f, -18.8f, 9.9f);
    MeshBvh bvh(test::box_mesh(lo, hi));
    VoxelizeOptions o;
    o.spacing = 0.25;
    o.mode = VoxelizeMode::antialiased;
    const Volume v = voxelize_mesh(bvh, o);
    const auto path = std::filesystem::temp_directory_path() /
                      ("voxray-voxelize-box-" + std::to_string(std::random_device{}()) + ".nrrd");
    write_nrrd(v, path.string());
    const Volume back = read_volume(path.string());
    std::filesystem::remove(path);
    ASSERT_EQ(back.dims(), v.dims());
    ASSERT_EQ(back.type(), VoxelType::f32);
    // Inside voxels' world extent, and the coverage centroid and projected lengths.
    const GridGeometry& g = back.geometry();
    Vec3d ilo(1e30), ihi(-1e30), centroid(0.0);
    double sum = 0.0;
    for (int k = 0; k < back.dims().z; ++k)
        for (int j = 0; j < back.dims().y; ++j)
            for (int i = 0; i < back.dims().x; ++i) {
                const double c = value_at(back, i, j, k);
                if (c <= 0.0) continue;
                const Vec3d p = g.world_from_index(Vec3d(i, j, k));
                ilo = glm::min(ilo, p);
                ihi = glm::max(ihi, p);
                centroid += c * p;
                sum += c;
            }
    centroid /= sum;
    const double h = 0.25;
    for (int a = 0; a < 3; ++a) {
        // Voxels touching the box: centres within h/2 of its faces.
        EXPECT_GT(ilo[a], double(lo[a]) - 0.5 * h - 1e-6);
        EXPECT_LT(ilo[a], double(lo[a]) + 0.5 * h + 1e-6);
        EXPECT_GT(ihi[a], double(hi[a]) - 0.5 * h - 1e-6);
        EXPECT_LT(ihi[a], double(hi[a]) + 0.5 * h + 1e-6);
        // Exact along rows, sub-row centres across: the centroid within h / 16.
        EXPECT_NEAR(centroid[a], 0.5 * (double(lo[a]) + double(hi[a])), h / 16.0) << "axis " << a;
    }
    const Vec3f ext = hi - lo;
    EXPECT_NEAR(sum * h * h * h, double(ext.x) * ext.y * ext.z, 1e-3 * double(ext.x) * ext.y * ext.z);
    std::printf("box: centroid error (%.2e, %.2e, %.2e) mm, volume %.5f vs %.5f mm^3\n",
                centroid.x - 0.5 * (lo.x + hi.x), centroid.y - 0.5 * (lo.y + hi.y), centroid.z - 0.5 * (lo.z + hi.z),
                sum * h * h * h, double(ext.x) * ext.y * ext.z);
}

TEST(VoxelizeCsg, SphereBinaryAndAntialiasedVolume) {
    const float r = 10.f;
    const Vec3f c(0.37f, -0.21f, 0.11f);
    const CsgNode root = csg_sphere(c, r);
    const CsgSolid solid(root);
    VoxelizeOptions o;
    o.spacing = 1.0;
    const Volume bin = voxelize_csg(solid, o);
    o.mode = VoxelizeMode::antialiased;
    const Volume aa = voxelize_csg(solid, o);
    const double v = kSphereVolume(r);
    const double err_bin = std::abs(voxel_sum(bin) - v) / v, err_aa = std::abs(voxel_sum(aa) - v) / v;
    std::printf("CSG sphere r=10 h=1: binary volume error %.4f%%, antialiased %.4f%%; area from coverage %.3f%%\n",
                100 * err_bin, 100 * err_aa, 100 * (area_from_coverage(aa) / (4 * kPi * r * r) - 1));
    EXPECT_LT(err_bin, 2.0 * std::pow(1.0 / r, 1.5));
    EXPECT_LT(err_aa, 0.001);
    EXPECT_LT(err_aa, err_bin);
}

// CSG has no closest-point query: its sdf comes from the rows' boundary crossings and their
// tangent planes. Against |p - c| - r for a sphere and the exact box distance (edges, corners).
TEST(VoxelizeCsg, SignedDistanceFromRowCrossings) {
    const float r = 10.f;
    const Vec3f c(0.37f, -0.21f, 0.11f);
    const CsgNode sphere_root = csg_sphere(c, r);
    const CsgSolid sphere(sphere_root);
    CsgNode box_root;
    const Vec3f lo(-3.1f, -2.2f, -1.7f), hi(2.9f, 2.4f, 1.3f);
    box_root.primitive = CsgBox{lo, hi};
    const CsgSolid box(box_root);
    VoxelizeOptions o;
    o.spacing = 1.0;
    o.mode = VoxelizeMode::sdf;
    o.sdf_band = 3.f;
    auto box_distance = [&](const Vec3d& p) {
        const Vec3d q = glm::abs(p - Vec3d(0.5f * (lo + hi))) - Vec3d(0.5f * (hi - lo));
        return glm::length(glm::max(q, 0.0)) + std::min(std::max({q.x, q.y, q.z}), 0.0);
    };
    for (int which = 0; which < 2; ++which) {
        const Volume sdf = voxelize_csg(which == 0 ? sphere : box, o);
        double max_err = 0.0, sum_err = 0.0, max_face_err = 0.0;
        uint64_t n = 0, n_face = 0;
        for (int k = 0; k < sdf.dims().z; ++k)
            for (int j = 0; j < sdf.dims().y; ++j)
                for (int i = 0; i < sdf.dims().x; ++i) {
                    const Vec3d p = sdf.geometry().world_from_index(Vec3d(i, j, k));
                    const double d = which == 0 ? glm::length(p - Vec3d(c)) - double(r) : box_distance(p);
                    const double truth = std::clamp(d, -3.0, 3.0);
                    const double err = std::abs(double(sdf.data<float>()[sdf.index(i, j, k)]) - truth);
                    max_err = std::max(max_err, err);
                    if (std::abs(d) < 3.0) sum_err += err, ++n;
                    // In front of a face, more than a voxel from its edges, the closest point is
                    // the crossing of the row through the voxel: exact up to float rounding.
                    const Vec3d q = glm::abs(p - Vec3d(0.5f * (lo + hi))) - Vec3d(0.5f * (hi - lo));
                    const bool face_region = which == 1 && ((q.x > 0 && q.y < -1 && q.z < -1) ||
                                                            (q.y > 0 && q.x < -1 && q.z < -1) ||
                                                            (q.z > 0 && q.x < -1 && q.y < -1));
                    if (face_region && d < 3.0) max_face_err = std::max(max_face_err, err), ++n_face;
                }
        std::printf("CSG %s h=1 sdf: max |error| %.4f mm (in front of faces %.5f, %llu voxels), mean %.5f mm over %llu voxels "
                    "within the band\n",
                    which == 0 ? "sphere r=10" : "box", max_err, max_face_err, (unsigned long long)n_face, sum_err / n, (unsigned long long)n);
        EXPECT_NE(sdf.metadata.at("content").find("negative inside"), std::string::npos);
        // Sphere: tangent planes at crossings at most ~h/2 from the closest point. Box: exact in
        // front of faces; at edges and corners the closest point (on the edge) may lie up to h/2
        // from every crossing, which costs up to ~0.2 h there.
        EXPECT_LT(max_err, which == 0 ? 0.05 : 0.25);
        EXPECT_LT(sum_err / n, which == 0 ? 0.02 : 0.05);
        if (which == 1) {
            EXPECT_GT(n_face, 50u);
            EXPECT_LT(max_face_err, 1e-4);
        }
    }
}

// The seed's precision experiment: a CSG sphere r = 10 mm voxelized at h = 1 mm, anti-aliased;
// the radius of the 0.5 iso-surface of the trilinear interpolant along many directions.
// Measured: mean |dr| 0.042 voxel, max 0.109 voxel, mean dr -0.023 voxel, the same for 2x2 to
// 16x16 sub-rows: the sub-rows have converged and what remains is the reconstruction itself (the
// exact cube-averaged coverage of a convex surface is below 0.5 on the surface, by curvature, and
// trilinear interpolation of it is not the surface). Bounds: mean 0.05, max 0.15 voxel.
TEST(VoxelizeCsg, IsoSurfaceRadiusOfAntialiasedSphere) {
    const float r = 10.f;
    const Vec3f c(0.37f, -0.21f, 0.11f);
    const CsgNode root = csg_sphere(c, r);
    const CsgSolid solid(root);
    const std::vector<Vec3d> dirs = sphere_directions(2000);
    double mean_at[17] = {};
    for (int k : {2, 4, 8, 16}) {
        VoxelizeOptions o;
        o.spacing = 1.0;
        o.mode = VoxelizeMode::antialiased;
        o.supersample = k;
        const Volume aa = voxelize_csg(solid, o);
        double sum = 0.0, max_abs = 0.0, mean_signed = 0.0;
        for (const Vec3d& d : dirs) {
            const double dr = iso_radius(aa, Vec3d(c), d, r - 3.0, r + 3.0) - r;
            sum += std::abs(dr);
            mean_signed += dr;
            max_abs = std::max(max_abs, std::abs(dr));
        }
        const double mean_abs = sum / dirs.size();
        mean_signed /= dirs.size();
        std::printf("iso-surface 0.5 of the antialiased CSG sphere r=10 h=1 (%dx%d sub-rows), %zu directions: mean "
                    "|dr| %.4f voxel, max |dr| %.4f voxel, mean dr %+.4f voxel\n",
                    k, k, dirs.size(), mean_abs, max_abs, mean_signed);
        mean_at[k] = mean_abs;
        if (k == 4) {
            EXPECT_LT(mean_abs, 0.05);
            EXPECT_LT(max_abs, 0.15);
            EXPECT_LT(std::abs(mean_signed), 0.05);
        }
    }
    EXPECT_NEAR(mean_at[4], mean_at[16], 0.005);  // sub-row sampling has converged at 4x4
}

// Onto a given anisotropic grid (a CT's 0.9 x 0.9 x 1.5 mm voxels, an origin off the lattice):
// the inside count times the voxel volume is the sphere's volume, and other modes refuse.
TEST(VoxelizeCsg, OntoAGivenAnisotropicGrid) {
    const CsgNode root = csg_sphere(Vec3f(1.3f, -0.4f, 2.2f), 10.f);
    const CsgSolid sphere(root);
    GridGeometry g;
    g.dims = Vec3i(30, 30, 20);
    g.spacing = Vec3d(0.9, 0.9, 1.5);
    g.origin = Vec3d(-12.0, -13.0, -12.5);
    VoxelizeOptions o;
    o.grid = g;
    VoxelizeStats stats;
    const Volume v = voxelize_csg(sphere, o, &stats);
    EXPECT_EQ(v.dims(), g.dims);
    EXPECT_EQ(v.geometry().origin, g.origin);
    const double truth = 4.0 / 3.0 * kPi * 1000.0;
    std::printf("sphere r=10 onto a 0.9x0.9x1.5 grid: %.2f mm^3 vs %.2f (%.3f%%)\n", stats.inside_volume_mm3, truth,
                100 * (stats.inside_volume_mm3 / truth - 1));
    EXPECT_NEAR(stats.inside_volume_mm3 / truth, 1.0, 0.01);
    o.mode = VoxelizeMode::antialiased;
    EXPECT_THROW(voxelize_csg(sphere, o), Error);
    o.mode = VoxelizeMode::sdf;  // sdf needs one spacing on axis-aligned rows
    EXPECT_THROW(voxelize_csg(sphere, o), Error);
}

// The signed distance onto a given axis-aligned grid of one spacing whose origin is off the
// solid's own lattice (a mill stock's grid): within a voxel of the surface it is the sphere's
// closed-form distance |x - c| - r.
// Beyond the splat's three voxels the nearest sample comes from a feature transform over the
// sample cells (voxelize.cpp sample_distances): a wide band (8 voxels) against |p - c| - r.
// The nearest sample cell can hold a sample up to a voxel from the nearest sample; that costs
// nothing in front of flat or gently curved parts and most near the medial axis, where every
// direction is almost as near (0.21 voxel at 7.4 voxels inside this sphere of 10).
TEST(VoxelizeCsg, SignedDistanceFarFromTheSurface) {
    const Vec3f c(0.37f, -0.21f, 0.11f);
    const CsgSolid sphere(csg_sphere(c, 10.f));
    VoxelizeOptions o;
    o.spacing = 1.0;
    o.mode = VoxelizeMode::sdf;
    o.sdf_band = 8.f;
    const Volume sdf = voxelize_csg(sphere, o);
    double max_near = 0.0, max_far = 0.0, sum_far = 0.0;
    uint64_t n_far = 0;
    for (int k = 0; k < sdf.dims().z; ++k)
        for (int j = 0; j < sdf.dims().y; ++j)
            for (int i = 0; i < sdf.dims().x; ++i) {
                const Vec3d p = sdf.geometry().world_from_index(Vec3d(i, j, k));
                const double d = glm::length(p - Vec3d(c)) - 10.0;
                if (std::abs(d) >= 8.0) continue;
                const double err = std::abs(double(sdf.data<float>()[sdf.index(i, j, k)]) - d);
                if (std::abs(d) < 3.0) max_near = std::max(max_near, err);
                else max_far = std::max(max_far, err), sum_far += err, ++n_far;
            }
    std::printf("CSG sphere r=10 h=1 sdf, band 8: max |error| %.4f mm within 3 voxels, %.4f beyond (mean %.5f over %llu voxels)\n",
                max_near, max_far, sum_far / double(n_far), (unsigned long long)n_far);
    EXPECT_GT(n_far, 5000u);
    EXPECT_LT(max_near, 0.05);
    EXPECT_LT(max_far, 0.25);
    EXPECT_LT(sum_far / double(n_far), 0.02);
}

TEST(VoxelizeCsg, SignedDistanceOntoAGivenCubicGrid) {
    const Vec3f c(1.3f, -0.4f, 2.2f);
    const CsgSolid sphere(csg_sphere(c, 10.f));
    GridGeometry g;
    g.dims = Vec3i(40, 44, 36);
    g.spacing = Vec3d(0.6);
    g.origin = Vec3d(-11.07, -13.31, -8.45);
    VoxelizeOptions o;
    o.grid = g;
    o.mode = VoxelizeMode::sdf;
    const Volume v = voxelize_csg(sphere, o);
    ASSERT_EQ(v.dims(), g.dims);
    EXPECT_EQ(v.geometry().origin, g.origin);
    double worst = 0.0;
    int near = 0;
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
                const double truth = glm::length(g.world_from_index(Vec3d(i, j, k)) - Vec3d(c)) - 10.0;
                if (std::abs(truth) > 0.6) continue;
                ++near;
                worst = std::max(worst, std::abs(v.value(i, j, k) - truth));
            }
    EXPECT_GT(near, 1000);
    EXPECT_LT(worst, 0.05 * 0.6) << "worst |sdf - closed form| within a voxel of the surface: " << worst;
}

}  // namespace
}  // namespace voxray
