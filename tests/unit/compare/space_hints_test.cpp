// space_hints on the cases it names: a CT-like iso-surface box in LPS world (off the origin in x
// and y, as a DICOM scan's usually is) against meshes in other units and axis conventions.
#include <gtest/gtest.h>

#include <cstdio>

#include "voxray/analysis/compare/space_hints.h"

namespace voxray {
namespace {

Bounds3f box(const Vec3f& lo, const Vec3f& hi) {
    Bounds3f b;
    b.expand(lo);
    b.expand(hi);
    return b;
}

const Bounds3f kVolume = box(Vec3f(20.f, 60.f, -300.f), Vec3f(180.f, 240.f, -120.f));

Bounds3f scaled(const Bounds3f& b, float s) { return box(b.lo * s, b.hi * s); }
Bounds3f negated(const Bounds3f& b, const Vec3f& axes) { return box(b.lo * axes, b.hi * axes); }

std::vector<SpaceHint> hints_for(const Bounds3f& mesh) {
    std::vector<SpaceHint> hints = space_hints(mesh, kVolume);
    for (const SpaceHint& h : hints) std::printf("[%s] %s\n", h.flag.c_str(), h.message.c_str());
    return hints;
}

bool says(const SpaceHint& h, const std::string& words) { return h.message.find(words) != std::string::npos; }

TEST(SpaceHints, NoneWhenTheBoxesAgree) {
    EXPECT_TRUE(hints_for(kVolume).empty());
    // A mesh a little smaller and off by a few mm (trimmed, not yet registered) agrees too.
    EXPECT_TRUE(hints_for(box(kVolume.lo + Vec3f(12.f, 3.f, 9.f), kVolume.hi - Vec3f(2.f, 10.f, 4.f))).empty());
    EXPECT_TRUE(space_hints(Bounds3f{}, kVolume).empty());
}

TEST(SpaceHints, NoneForAPartOfTheObject) {
    // One vertebra of the scan: a tenth of its size, inside its box, where it belongs; scaled by
    // 10 it would leave the box, so it is not a mesh in cm.
    const Vec3f lo = kVolume.lo + 0.5f * kVolume.extent();
    EXPECT_TRUE(hints_for(box(lo, lo + 0.1f * kVolume.extent())).empty());
}

TEST(SpaceHints, MeshInCentimetres) {
    const auto hints = hints_for(scaled(kVolume, 0.1f));
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "--mesh-units cm");
    EXPECT_TRUE(says(hints[0], "is 10.0x smaller than the volume's; if the mesh is in centimetres"));
    EXPECT_TRUE(says(hints[0], "to 100% scaled by 10"));
}

TEST(SpaceHints, MeshInInches) {
    // A slightly trimmed mesh: the ratio is near 25.4, not exactly it.
    const Bounds3f mesh = box(kVolume.lo + Vec3f(3.f), kVolume.hi - Vec3f(1.f));
    const auto hints = hints_for(scaled(mesh, 1.f / 25.4f));
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "--mesh-units in");
    EXPECT_TRUE(says(hints[0], "is 26.0x smaller than the volume's; if the mesh is in inches, add --mesh-units in"));
}

TEST(SpaceHints, MeshInMetres) {
    const auto hints = hints_for(scaled(kVolume, 0.001f));
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "--mesh-units m");
    EXPECT_TRUE(says(hints[0], "is 1000x smaller than the volume's; if the mesh is in metres, add --mesh-units m"));
}

TEST(SpaceHints, VolumeSpacingInOtherUnits) {
    // The mesh 10x larger: no --mesh-units value fixes that, the volume's spacing is suspect.
    const auto hints = hints_for(scaled(kVolume, 10.f));
    ASSERT_GE(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "");
    EXPECT_TRUE(says(hints[0], "10.0x larger than the volume's; the volume's spacing may be in centimetres"));
}

TEST(SpaceHints, RasMesh) {
    const auto hints = hints_for(negated(kVolume, Vec3f(-1.f, -1.f, 1.f)));
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "--mesh-space ras");
    EXPECT_TRUE(says(hints[0], "overlap by 0% (IoU), but by 100% with the mesh's x and y negated"));
}

TEST(SpaceHints, RasMeshInCentimetres) {
    const auto hints = hints_for(scaled(negated(kVolume, Vec3f(-1.f, -1.f, 1.f)), 0.1f));
    ASSERT_EQ(hints.size(), 2u);
    EXPECT_EQ(hints[0].flag, "--mesh-units cm");
    EXPECT_EQ(hints[1].flag, "--mesh-space ras");
}

TEST(SpaceHints, InVesaliusMirroredY) {
    const auto hints = hints_for(negated(kVolume, Vec3f(1.f, -1.f, 1.f)));
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "--mesh-scale 1,-1,1");  // issue 15: the note used to say no flag undoes it
    EXPECT_TRUE(says(hints[0], "with the mesh's y negated, as InVesalius writes its meshes; add --mesh-scale 1,-1,1"));
}

TEST(SpaceHints, MirrorAboutTheVolumeCentreIsInvisible) {
    // The volume's box is symmetric about its centre: a mesh mirrored there has the same box.
    const Vec3f c = kVolume.center();
    const Bounds3f mirrored = box(Vec3f(2.f * c.x - kVolume.hi.x, 2.f * c.y - kVolume.hi.y, kVolume.lo.z),
                                  Vec3f(2.f * c.x - kVolume.lo.x, 2.f * c.y - kVolume.lo.y, kVolume.hi.z));
    EXPECT_TRUE(hints_for(mirrored).empty());
}

TEST(SpaceHints, SameSizeElsewhere) {
    // Voxel-index coordinates of a 1 mm scan: the right size, the wrong place, no mirror helps.
    const Bounds3f mesh = box(Vec3f(0.f), kVolume.extent());
    const auto hints = hints_for(mesh);
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "");
    EXPECT_TRUE(says(hints[0], "the same size but overlap by 0% only: the mesh's centre is (-20.0, -60.0, 300.0) mm"));
}

}  // namespace
}  // namespace voxray

namespace voxray {
namespace {

// voxray info's hint from a mesh's size alone (issue 15: a part 0.15 "mm" across).
TEST(MeshSizeHints, TinyMeshIsProbablyInMetres) {
    const auto hints = mesh_size_hints(Bounds3f{Vec3f(0.f), Vec3f(0.1f, 0.08f, 0.07f)});
    ASSERT_EQ(hints.size(), 1u);
    EXPECT_EQ(hints[0].flag, "--mesh-units m");
    EXPECT_NE(hints[0].message.find("probably in metres"), std::string::npos) << hints[0].message;
}

TEST(MeshSizeHints, NoneForAPlausiblePartNorAnEmptyBox) {
    EXPECT_TRUE(mesh_size_hints(Bounds3f{Vec3f(0.f), Vec3f(24.f, 16.f, 10.f)}).empty());
    EXPECT_TRUE(mesh_size_hints(Bounds3f{Vec3f(0.f), Vec3f(2.f, 0.f, 0.f)}).empty());  // a 2 mm pin is fine
    EXPECT_TRUE(mesh_size_hints(Bounds3f{}).empty());
    EXPECT_EQ(mesh_size_hints(Bounds3f{Vec3f(0.f), Vec3f(3e4f, 1e4f, 1e4f)}).size(), 1u);  // 33 m
}

}  // namespace
}  // namespace voxray
