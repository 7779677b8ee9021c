// voxray compare against closed forms (issue 5, "Accuracy"):
//  - an icosphere of circumradius R against a volume whose iso-surface is the sphere of radius r:
//    every mesh sample's signed deviation is |p - c| - r, every iso sample's is its distance to
//    the polyhedron (computed here by brute force over the faces, in double);
//  - a sphere mesh with a known 0.3 mm bump: the deviation map finds it, amplitude within 0.02
//    voxel;
//  - the volume's own extracted iso-surface: deviation ~0; shifted by half a voxel: fails.
// The volume is the signed distance r - |x - c| sampled on the grid (f32), so its trilinear
// iso-surface is the sphere to within the interpolation error of |x| (~h^2 / (4 r)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../surface/test_meshes.h"
#include "sphere_field.h"
#include "voxray/analysis/compare/compare.h"

namespace voxray {
namespace {

constexpr double kH = 0.5;                    // voxel, mm
const Vec3d kCentre(0.13, -0.21, 0.07);       // off the lattice
constexpr double kR = 10.0;                   // the volume's sphere

Volume sphere_distance_volume() { return test::sphere_signed_distance(kCentre, kR, -1.f); }

// Icosahedron subdivided `levels` times, vertices on the sphere of radius R about kCentre
// (tests/unit/surface/test_meshes.h).
TriangleMesh icosphere(int levels, double R) { return *test::icosphere_mesh(Vec3f(kCentre), float(R), levels); }

// Distance from p to the closest point of triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double point_triangle_distance(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const Vec3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
    const Vec3d bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const Vec3d cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const double denom = 1.0 / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

double distance_to_mesh(const TriangleMesh& m, const Vec3d& p) {
    double best = INFINITY;
    for (const auto& t : m.triangles)
        best = std::min(best, point_triangle_distance(p, Vec3d(m.positions[t.x]), Vec3d(m.positions[t.y]), Vec3d(m.positions[t.z])));
    return best;
}

CompareOptions options() {
    CompareOptions o;
    o.iso = 0.0;
    o.tolerance_mm = 0.1;
    o.samples_per_mm2 = 2.0;
    return o;
}

TEST(CompareAccuracy, IcosphereAgainstTheSphereMatchesClosedForm) {
    const Volume volume = sphere_distance_volume();
    const double R = 10.3;
    const TriangleMesh ico = icosphere(3, R);
    const CompareResult r = run_compare(volume, ico, options());

    double max_err_mesh = 0, max_truth_mesh = 0;
    for (size_t i = 0; i < r.mesh_samples.size(); ++i) {
        const double truth = glm::length(r.mesh_samples[i].point - kCentre) - kR;
        ASSERT_TRUE(std::isfinite(r.mesh_to_iso[i].distance));
        max_err_mesh = std::max(max_err_mesh, std::abs(r.mesh_to_iso[i].distance - truth));
        max_truth_mesh = std::max(max_truth_mesh, std::abs(truth));
    }
    double max_err_iso = 0, max_truth_iso = 0;
    for (size_t i = 0; i < r.iso_samples.size(); i += 7) {  // every 7th: brute force is O(faces)
        // Inside the icosphere (its inradius exceeds r), so the mesh lies outside: positive.
        const double truth = distance_to_mesh(ico, r.iso_samples[i].point);
        max_err_iso = std::max(max_err_iso, std::abs(r.iso_to_mesh[i].distance - truth));
        max_truth_iso = std::max(max_truth_iso, truth);
    }
    std::printf("icosphere R=%.1f vs sphere r=%.1f at h=%.1f: mesh->iso max error %.5f mm (%.4f voxel) over %zu samples; "
                "iso->mesh max error %.5f mm (%.4f voxel); Hausdorff %.4f / %.4f mm (closed form %.4f / %.4f)\n",
                R, kR, kH, max_err_mesh, max_err_mesh / kH, r.mesh_samples.size(), max_err_iso, max_err_iso / kH,
                r.mesh_stats.hausdorff, r.iso_stats_dev.hausdorff, max_truth_mesh, max_truth_iso);
    EXPECT_LT(max_err_mesh, 0.02 * kH);
    EXPECT_LT(max_err_iso, 0.02 * kH);
    EXPECT_NEAR(r.mesh_stats.hausdorff, R - kR, 0.02 * kH);  // at the vertices
    EXPECT_NEAR(r.iso_stats_dev.hausdorff, max_truth_iso, 0.02 * kH);
    EXPECT_GT(r.mesh_stats.min, 0.0);  // all excess: the mesh is outside everywhere
    EXPECT_FALSE(r.pass);              // 0.3 mm is beyond the 0.1 mm tolerance
}

TEST(CompareAccuracy, KnownBumpIsFoundWithItsAmplitude) {
    const Volume volume = sphere_distance_volume();
    TriangleMesh mesh = icosphere(5, kR);
    const Vec3d axis = glm::normalize(Vec3d(1, 1, 1));
    const double amplitude = 0.3, sigma = 2.0;
    std::vector<double> truth(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3d n = glm::normalize(Vec3d(mesh.positions[i]) - kCentre);
        const double along = glm::length(kR * n - kR * axis);  // chord distance from the bump's centre
        const double bump = amplitude * std::exp(-0.5 * along * along / (sigma * sigma));
        mesh.positions[i] = Vec3f(kCentre + (kR + bump) * n);
        truth[i] = glm::length(Vec3d(mesh.positions[i]) - kCentre) - kR;
    }
    const CompareResult r = run_compare(volume, mesh, options());
    double max_err = 0;
    for (size_t i = 0; i < mesh.positions.size(); ++i) max_err = std::max(max_err, std::abs(r.vertex_deviation[i] - truth[i]));
    ASSERT_FALSE(r.regions.empty());
    const DeviationRegion& worst = r.regions[0];
    const Vec3d expected_centre = kCentre + kR * axis;
    std::printf("bump %.2f mm: per-vertex max error %.5f mm (%.4f voxel); worst region %.2f mm^2 at %.2f mm from the bump, "
                "extreme %+.4f mm, %zu regions\n",
                amplitude, max_err, max_err / kH, worst.area_mm2, glm::length(worst.centre - expected_centre),
                worst.extreme_mm, r.regions.size());
    EXPECT_LT(max_err, 0.02 * kH);
    EXPECT_TRUE(worst.excess);
    EXPECT_NEAR(worst.extreme_mm, amplitude, 0.02 * kH);
    EXPECT_LT(glm::length(worst.centre - expected_centre), 0.5);
    EXPECT_EQ(r.regions.size(), 1u);
}

TEST(CompareAccuracy, OwnIsoSurfaceIsNearZeroAndAHalfVoxelShiftFails) {
    const Volume volume = sphere_distance_volume();
    IsosurfaceOptions io;
    io.iso = 0.f;
    const TriangleMesh own = extract_isosurface(volume, io);
    CompareOptions o = options();
    o.tolerance_mm = 0.05 * kH;
    const CompareResult same = run_compare(volume, own, o);
    std::printf("own iso-surface: Hausdorff %.5f mm (%.4f voxel), mean |d| %.6f mm, within %.1f%%, %s\n", same.hausdorff_mm,
                same.hausdorff_mm / kH, same.mesh_stats.mean_abs, 100 * same.mesh_stats.within_tolerance,
                same.pass ? "PASS" : "FAIL");
    EXPECT_LT(same.hausdorff_mm, 0.02 * kH);
    EXPECT_TRUE(same.pass);
    ASSERT_TRUE(same.overlap);
    EXPECT_GT(same.overlap->dice, 0.999);

    TriangleMesh shifted = own;
    for (Vec3f& p : shifted.positions) p.x += float(0.5 * kH);
    const CompareResult moved = run_compare(volume, shifted, o);
    std::printf("shifted by half a voxel: Hausdorff %.4f mm (%.3f voxel), within %.1f%%, %s\n", moved.hausdorff_mm,
                moved.hausdorff_mm / kH, 100 * moved.mesh_stats.within_tolerance, moved.pass ? "PASS" : "FAIL");
    EXPECT_FALSE(moved.pass);
    EXPECT_NEAR(moved.hausdorff_mm, 0.5 * kH, 0.02 * kH);
    EXPECT_LT(moved.mesh_stats.within_tolerance, 0.5);
}

// --reconstruction tricubic: the interpolating B-spline reproduces the smooth distance field
// better than trilinear, so the measured deviations come closer to the closed form.
TEST(CompareAccuracy, TricubicReconstructionIsCloserStill) {
    const Volume volume = sphere_distance_volume();
    const TriangleMesh ico = icosphere(3, 10.3);
    double max_err[2] = {0, 0};
    for (int cubic = 0; cubic < 2; ++cubic) {
        CompareOptions o = options();
        if (cubic) o.sampling.reconstruction = Reconstruction::tricubic_bspline, o.sampling.prefilter = true;
        const CompareResult r = run_compare(volume, ico, o);
        for (size_t i = 0; i < r.mesh_samples.size(); ++i)
            max_err[cubic] = std::max(max_err[cubic], std::abs(r.mesh_to_iso[i].distance -
                                                               (glm::length(r.mesh_samples[i].point - kCentre) - kR)));
    }
    std::printf("mesh->iso max error: trilinear %.5f voxel, tricubic %.5f voxel\n", max_err[0] / kH, max_err[1] / kH);
    EXPECT_LT(max_err[1], 0.5 * max_err[0]);
    EXPECT_LT(max_err[1], 0.002 * kH);  // measured 0.00045 voxel
}

// Issue 15: the distribution figures must be area-uniform. An icosphere (R = 10 mm, 5120 faces,
// vertices on the sphere) against the sphere's own 0.5 mm distance field, tricubic: every point
// of the mesh lies inside the sphere by |p - c| - R, whose area integrals over the polyhedron are
// computed here by quadrature of the triangles themselves (no compare code involved). Before the
// fix the vertices, which lie exactly on the sphere, held half the weight at the default density
// and the mean came out at half the closed form (-0.0036 against -0.0072 mm).
TEST(CompareAccuracy, DistributionStatisticsAreUniformInAreaAtAnyDensity) {
    const Volume volume = sphere_distance_volume();
    const TriangleMesh ico = icosphere(4, kR);
    ASSERT_EQ(ico.triangles.size(), 5120u);
    // Closed form by quadrature: each triangle cut into m^2 sub-triangles, centroid rule on each.
    const int m = 16;
    const double tol = 0.007;
    std::vector<std::pair<double, double>> truth_points;  // (deviation, area)
    double area = 0, sum = 0, sum2 = 0, within = 0;
    for (const auto& t : ico.triangles) {
        const Vec3d a(ico.positions[t.x]), b(ico.positions[t.y]), c(ico.positions[t.z]);
        const Vec3d e1 = (b - a) / double(m), e2 = (c - a) / double(m);
        const double sub_area = 0.5 * glm::length(glm::cross(e1, e2));
        for (int i = 0; i < m; ++i)
            for (int j = 0; i + j < m; ++j) {
                // The upward sub-triangle at (i, j) and, where it exists, the downward one.
                for (int down = 0; down < (i + j + 1 < m ? 2 : 1); ++down) {
                    const Vec3d centroid = down ? a + (i + 2.0 / 3.0) * e1 + (j + 2.0 / 3.0) * e2
                                                : a + (i + 1.0 / 3.0) * e1 + (j + 1.0 / 3.0) * e2;
                    const double d = glm::length(centroid - kCentre) - kR;
                    area += sub_area, sum += sub_area * d, sum2 += sub_area * d * d;
                    within += std::abs(d) <= tol ? sub_area : 0.0;
                    truth_points.emplace_back(d, sub_area);
                }
            }
    }
    const double mean = sum / area, rms = std::sqrt(sum2 / area), frac = within / area;
    std::sort(truth_points.begin(), truth_points.end());
    double median = 0, acc = 0;
    for (const auto& [d, w] : truth_points)
        if ((acc += w) >= 0.5 * area) { median = d; break; }

    for (double density : {0.0, 20.0, 200.0}) {
        CompareOptions o = options();
        o.samples_per_mm2 = density;  // 0: the default, one per voxel face (4 / mm^2 here)
        o.tolerance_mm = tol;
        o.overlap = false;
        o.sampling.reconstruction = Reconstruction::tricubic_bspline, o.sampling.prefilter = true;
        const CompareResult r = run_compare(volume, ico, o);
        const DeviationStats& s = r.mesh_stats;
        std::printf("density %g/mm^2 (%zu samples): mean %.5f +- %.5f (closed form %.5f), RMS %.5f (%.5f), median %.5f (%.5f), "
                    "within %.4f mm %.4f (%.4f), max %.5f min %.5f\n",
                    r.samples_per_mm2, r.mesh_samples.size(), s.mean, s.mean_standard_error, mean, s.rms, rms, s.p50, median, tol,
                    s.within_tolerance, frac, s.max, s.min);
        // k = 4 standard errors of the sample mean, plus 0.0003 mm for the reconstruction (the
        // tricubic field is within 0.00045 voxel of the sphere, TricubicReconstructionIsCloserStill).
        EXPECT_NEAR(s.mean, mean, 4 * s.mean_standard_error + 3e-4);
        EXPECT_NEAR(s.rms, rms, 0.03 * rms);
        EXPECT_NEAR(s.p50, median, 5e-4);
        EXPECT_NEAR(s.within_tolerance, frac, 0.02);
        EXPECT_NEAR(s.area_mm2, area, 1e-6 * area);
        // The extremes: the vertices lie on the sphere (max ~0), the deepest points are the faces' centres.
        EXPECT_NEAR(s.max, 0.0, 3e-4);
        EXPECT_NEAR(s.min, truth_points.front().first, 2e-3);
    }
}

// --align icp takes out a registration error before measuring: the volume's own iso-surface
// moved by (0.4, -0.3, 0.2) mm measures ~0 again, and the fit reports the motion it undid. (A
// sphere does not pin down rotation; the fit must not invent one.)
TEST(CompareAccuracy, IcpUndoesARegistrationOffset) {
    const Volume volume = sphere_distance_volume();
    IsosurfaceOptions io;
    io.iso = 0.f;
    TriangleMesh moved = extract_isosurface(volume, io);
    for (Vec3f& p : moved.positions) p += Vec3f(0.4f, -0.3f, 0.2f);
    CompareOptions o = options();
    o.tolerance_mm = 0.05 * kH;
    o.align = Alignment::icp;
    const CompareResult r = run_compare(volume, moved, o);
    std::printf("ICP: %s; Hausdorff after %.5f mm (%.4f voxel)\n", r.alignment_text.c_str(), r.hausdorff_mm, r.hausdorff_mm / kH);
    EXPECT_LT(r.hausdorff_mm, 0.02 * kH);
    EXPECT_TRUE(r.pass);
    EXPECT_NEAR(r.alignment[3][0], -0.4, 1e-3);
    EXPECT_NEAR(r.alignment[3][1], 0.3, 1e-3);
    EXPECT_NEAR(r.alignment[3][2], -0.2, 1e-3);
}

}  // namespace
}  // namespace voxray
