// Which side of the iso value the material lies on (issue 15). A signed distance that is
// negative inside (voxray voxelize --mode sdf) compared as if it were a CT gave Dice 0 and every
// deviation with the wrong sign; detected (from the mesh, or from the grid's border for a mesh
// far off), it measures like the CT it stands for.
#include <gtest/gtest.h>

#include <cmath>

#include "../surface/test_meshes.h"
#include "sphere_field.h"
#include "voxray/analysis/compare/compare.h"
#include "voxray/analysis/compare/polarity.h"
#include "voxray/voxelize/voxelize.h"

namespace voxray {
namespace {

const Vec3f kCentre(0.13f, -0.21f, 0.07f);
constexpr float kR = 10.f;

// The sphere's signed distance: +1 negative inside (an SDF), -1 positive inside (CT-like).
Volume sphere_field(float sign) { return test::sphere_signed_distance(Vec3d(kCentre), kR, sign); }

CompareOptions options() {
    CompareOptions o;
    o.iso = 0.0;
    o.tolerance_mm = 0.05;
    o.samples_per_mm2 = 2.0;
    return o;
}

TEST(Polarity, SignedDistanceIsDetectedAndMeasuresLikeTheDensity) {
    const TriangleMesh sphere = *test::icosphere_mesh(kCentre, kR, 5);
    const CompareResult sdf = run_compare(sphere_field(+1.f), sphere, options());
    const CompareResult ct = run_compare(sphere_field(-1.f), sphere, options());
    std::printf("SDF: material %s (%s); Dice %.4f, mean %+.5f mm; CT-like: material %s, Dice %.4f, mean %+.5f mm\n",
                material_side_name(sdf.polarity.material_below), sdf.polarity.how.c_str(), sdf.overlap->dice, sdf.mesh_stats.mean,
                material_side_name(ct.polarity.material_below), ct.overlap->dice, ct.mesh_stats.mean);
    EXPECT_TRUE(sdf.polarity.material_below);
    EXPECT_TRUE(sdf.polarity.detected);
    EXPECT_FALSE(ct.polarity.material_below);
    ASSERT_TRUE(sdf.overlap && ct.overlap);
    EXPECT_GT(sdf.overlap->dice, 0.99);  // was 0.000 before the polarity was read
    EXPECT_NEAR(sdf.overlap->dice, ct.overlap->dice, 1e-9);
    // The same deviations either way, sign included.
    EXPECT_NEAR(sdf.mesh_stats.mean, ct.mesh_stats.mean, 1e-5);
    EXPECT_NEAR(sdf.iso_stats_dev.mean, ct.iso_stats_dev.mean, 1e-5);
    EXPECT_TRUE(sdf.pass);
    bool noted = false;
    for (const std::string& n : sdf.notes) noted |= n.find("below the iso value") != std::string::npos;
    EXPECT_TRUE(noted);
}

TEST(Polarity, AnInsideOutMeshStillReadsTheCtRight) {
    TriangleMesh sphere = *test::icosphere_mesh(kCentre, kR, 4);
    for (Triangle& t : sphere.triangles) std::swap(t.y, t.z);  // every normal inward
    const Polarity p = material_polarity(sphere_field(-1.f), sphere, 0.0, MaterialSide::detect);
    EXPECT_FALSE(p.material_below) << p.how;
    EXPECT_GT(p.votes_above, 100u);
}

TEST(Polarity, AnOpenMeshUsesItsWinding) {
    TriangleMesh cap = *test::icosphere_mesh(kCentre, kR, 4);
    std::vector<Triangle> kept;
    for (const Triangle& t : cap.triangles)
        if (cap.positions[t.x].z > kCentre.z) kept.push_back(t);  // the upper half: open
    cap.triangles = kept;
    EXPECT_TRUE(material_polarity(sphere_field(+1.f), cap, 0.0, MaterialSide::detect).material_below);
    EXPECT_FALSE(material_polarity(sphere_field(-1.f), cap, 0.0, MaterialSide::detect).material_below);
}

// A mirroring initial transform (as --mesh-scale 1,-1,1 for InVesalius's meshes) turns an open
// mesh's winding inside out; compare turns it back, so the CT still reads as material above.
// (Found on the InVesalius cranium pair, whose bone mesh has 26 holes.)
TEST(Polarity, AMirroredOpenMeshKeepsItsOutside) {
    TriangleMesh cap = *test::icosphere_mesh(kCentre, kR, 4);
    std::vector<Triangle> kept;
    for (const Triangle& t : cap.triangles)
        if (cap.positions[t.x].z > kCentre.z) kept.push_back(t);
    cap.triangles = kept;
    Mat4d mirror(1.0);
    mirror[1][1] = -1.0;
    mirror[3][1] = 2.0 * kCentre.y;  // y -> 2 c_y - y: the cap onto itself
    CompareOptions o = options();
    o.initial_transform = mirror;
    const CompareResult r = run_compare(sphere_field(-1.f), cap, o);
    EXPECT_FALSE(r.polarity.material_below) << r.polarity.how;
    EXPECT_TRUE(r.polarity.detected);
    EXPECT_GT(r.mesh_stats.within_tolerance, 0.95);  // the cap lies on the sphere (the other half has no mesh: FAIL)
}

TEST(Polarity, FarFromTheSurfaceTheGridBorderDecides) {
    TriangleMesh far = *test::icosphere_mesh(kCentre + Vec3f(200.f, 0.f, 0.f), kR, 3);  // outside the grid
    const Polarity sdf = material_polarity(sphere_field(+1.f), far, 0.0, MaterialSide::detect);
    EXPECT_TRUE(sdf.material_below) << sdf.how;
    EXPECT_NE(sdf.how.find("border"), std::string::npos);
    EXPECT_FALSE(material_polarity(sphere_field(-1.f), far, 0.0, MaterialSide::detect).material_below);
}

TEST(Polarity, GivenSideIsTakenAndADisagreementNoted) {
    const TriangleMesh sphere = *test::icosphere_mesh(kCentre, kR, 4);
    CompareOptions o = options();
    o.material = MaterialSide::above;  // wrong for an SDF
    const CompareResult r = run_compare(sphere_field(+1.f), sphere, o);
    EXPECT_FALSE(r.polarity.material_below);
    EXPECT_FALSE(r.polarity.detected);
    bool noted = false;
    for (const std::string& n : r.notes) noted |= n.find("says material below") != std::string::npos;
    EXPECT_TRUE(noted) << r.polarity.how;
    EXPECT_LT(r.overlap->dice, 0.1);  // what was asked for, measured as asked
}

// The voxelizer's own SDF of a mesh (negative inside) against the mesh: the case.
TEST(Polarity, VoxelizedSdfOfTheMeshItself) {
    const auto box = test::box_mesh(Vec3f(-6.f, -4.f, -3.f), Vec3f(6.f, 4.f, 3.f));
    VoxelizeOptions vo;
    vo.spacing = 0.25;
    vo.mode = VoxelizeMode::sdf;
    const Volume sdf = voxelize_mesh(MeshBvh(box), vo);
    CompareOptions o = options();
    o.tolerance_mm = 0.1;
    const CompareResult r = run_compare(sdf, *box, o);
    std::printf("voxelized SDF of a box: material %s, Dice %.4f, missing %.3f mm^3 of %.3f, %s\n",
                material_side_name(r.polarity.material_below), r.overlap->dice, r.overlap->missing_mm3, r.overlap->mesh_mm3,
                r.pass ? "PASS" : "FAIL");
    EXPECT_TRUE(r.polarity.material_below);
    EXPECT_GT(r.overlap->dice, 0.98);
    EXPECT_TRUE(r.pass);
}

}  // namespace
}  // namespace voxray
