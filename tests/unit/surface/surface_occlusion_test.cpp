// Shadow queries by occlusion against the intersection queries they replace: the CSG
// intersector's occlusion (any_boundary) against first_boundary, and an opaque scene's
// transmittance (rtcOccluded1, clips and clip = false objects included) against next_hit.
#include <bit>
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "../csg/csg_test_util.h"
#include "test_meshes.h"
#include "voxray/surface/surface_scene.h"

using namespace voxray;
using namespace voxray::csg_test;

namespace {

// A plate minus a row of holes, and a transformed sphere beside it (normals through a transform).
CsgNode plate_tree() {
    std::vector<CsgNode> children{leaf(box({-4.f, -4.f, -1.f}, {4.f, 4.f, 1.f}))};
    for (int i = 0; i < 6; ++i) {
        const Vec3f c(-3.f + 1.2f * float(i), 0.3f * float(i % 3) - 0.3f, 0.f);
        children.push_back(leaf(CsgCylinder{c - Vec3f(0, 0, 2), c + Vec3f(0, 0, 2), 0.2f + 0.08f * float(i)}));
    }
    CsgNode sphere = with_transform(leaf(CsgSphere{Vec3f(0.f), 1.f}),
                                    glm::translate(Mat4d(1.0), glm::dvec3(6.0, 0.0, 0.0)) *
                                        glm::scale(Mat4d(1.0), glm::dvec3(1.0, 2.0, 0.5)));
    return node(CsgOp::union_, {node(CsgOp::difference, std::move(children)), sphere});
}

SurfaceObject csg_object(const CsgNode& tree, float opacity = 1.f, bool clip = true) {
    SurfaceObject o;
    o.name = "plate";
    o.solid = std::make_shared<CsgSolid>(tree);
    o.bounds = o.solid->bounds();
    o.material.opacity = opacity;
    o.clip = clip;
    return o;
}

SurfaceObject mesh_object(std::shared_ptr<TriangleMesh> mesh, float opacity = 1.f, bool clip = true) {
    SurfaceObject o;
    o.name = mesh->name;
    o.mesh = std::make_shared<MeshBvh>(mesh);
    o.bounds = o.mesh->bounds();
    o.material.opacity = opacity;
    o.clip = clip;
    return o;
}

// Rays from a cloud of points around the objects (some inside, some on the far side) in random
// directions, each with a tmax that sometimes ends short of what it would hit.
struct ShadowRays {
    std::vector<Ray> rays;
    std::vector<float> tmax;
    explicit ShadowRays(int n, uint32_t seed = 7) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> pos(-8.f, 8.f), len(0.f, 12.f);
        std::normal_distribution<float> dir;
        for (int i = 0; i < n; ++i) {
            Vec3f d(dir(rng), dir(rng), dir(rng));
            if (glm::length(d) < 1e-3f) d = Vec3f(0, 0, 1);
            rays.push_back(Ray{Vec3f(pos(rng), pos(rng) * 0.6f, pos(rng) * 0.4f), glm::normalize(d)});
            tmax.push_back(i % 5 == 0 ? kInfinity : len(rng));
        }
    }
};

}  // namespace

TEST(NextBelow, IsNextafterTowardsMinusInfinity) {
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> xs = {0.f, -0.f, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                             std::numeric_limits<float>::min(), 1.f, -1.f, 1e-30f, 3.5e7f, -2.25f,
                             std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(), inf, -inf};
    std::mt19937 rng(3);
    for (int i = 0; i < 10000; ++i) xs.push_back(std::bit_cast<float>(uint32_t(rng())));
    for (float x : xs) {
        const float want = std::nextafter(x, -inf), got = next_below(x);
        if (std::isnan(want)) {
            EXPECT_TRUE(std::isnan(got));
            continue;
        }
        EXPECT_EQ(std::bit_cast<uint32_t>(got), std::bit_cast<uint32_t>(want)) << "x = " << x;
    }
}

TEST(CsgOcclusion, AnyBoundaryIsFirstBoundaryWithoutTheHit) {
    const CsgSolid s(plate_tree());
    const ShadowRays r(20000);
    int found = 0;
    for (size_t i = 0; i < r.rays.size(); ++i)
        for (float tmin : {-kInfinity, -1e-45f, 0.5f, 3.f}) {
            BoundaryHit h;
            const bool first = s.first_boundary(r.rays[i], tmin, r.tmax[i], h);
            ASSERT_EQ(s.any_boundary(r.rays[i], tmin, r.tmax[i]), first) << "ray " << i << ", tmin " << tmin;
            found += first;
        }
    EXPECT_GT(found, 10000);  // the rays do meet the solid
}

TEST(SurfaceShadows, OpaqueTransmittanceIsWhetherNextHitFindsOne) {
    // Clipped and unclipped objects behind a clip plane, so every branch of the clipped query runs.
    ClipDesc clip;
    clip.point = Vec3f(0.5f, 0.f, 0.f);
    clip.normal = Vec3f(1.f, 0.f, 0.f);
    clip.surfaces = true;
    for (const bool clipped : {false, true}) {
        std::vector<SurfaceObject> objects;
        objects.push_back(csg_object(plate_tree()));
        objects.push_back(mesh_object(test::icosphere_mesh(Vec3f(0.f, 4.f, 2.f), 1.5f, 3), 1.f, false));
        const SurfaceScene s(std::move(objects), clipped ? std::vector<ClipDesc>{clip} : std::vector<ClipDesc>{});
        ASSERT_TRUE(s.all_opaque());
        const ShadowRays r(20000, 11);
        int blocked = 0;
        for (size_t i = 0; i < r.rays.size(); ++i) {
            SurfaceHit h;
            const bool hit = s.next_hit(r.rays[i], 0.f, r.tmax[i], h);
            ASSERT_EQ(s.transmittance(r.rays[i], 0.f, r.tmax[i]), hit ? 0.f : 1.f) << "ray " << i;
            blocked += hit;
        }
        EXPECT_GT(blocked, 2000);
        EXPECT_LT(blocked, 18000);
    }
}

TEST(SurfaceShadows, PacketTransmittancesAreTheOneByOneOnes) {
    // Packets of every size from 1 to 16 over opaque scenes (one occlusion packet, CSG and mesh
    // in it), a clipped one and a translucent one (both one by one), against transmittance().
    ClipDesc clip;
    clip.point = Vec3f(0.5f, 0.f, 0.f);
    clip.normal = Vec3f(1.f, 0.f, 0.f);
    clip.surfaces = true;
    for (const int variant : {0, 1, 2}) {
        std::vector<SurfaceObject> objects;
        objects.push_back(csg_object(plate_tree(), variant == 2 ? 0.5f : 1.f));
        objects.push_back(mesh_object(test::icosphere_mesh(Vec3f(0.f, 4.f, 2.f), 1.5f, 3)));
        const SurfaceScene s(std::move(objects), variant == 1 ? std::vector<ClipDesc>{clip} : std::vector<ClipDesc>{});
        const ShadowRays r(16 * 600, 13);
        int blocked = 0;
        size_t next = 0;
        for (int packet = 0; next + SurfaceScene::kMaxPacket <= r.rays.size(); ++packet) {
            const int n = 1 + packet % SurfaceScene::kMaxPacket;
            float got[SurfaceScene::kMaxPacket];
            s.transmittances(&r.rays[next], 0.f, &r.tmax[next], n, got);
            for (int i = 0; i < n; ++i) {
                const float want = s.transmittance(r.rays[next + size_t(i)], 0.f, r.tmax[next + size_t(i)]);
                ASSERT_EQ(got[i], want) << "variant " << variant << ", packet of " << n << ", ray " << next + size_t(i);
                blocked += want < 1.f;
            }
            next += size_t(n);
        }
        EXPECT_GT(blocked, 800) << "variant " << variant;  // the rays do meet the surfaces
    }
}
