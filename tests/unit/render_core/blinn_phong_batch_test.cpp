// The SIMD Blinn-Phong batch against the scalar shade_blinn_phong, sample by sample: random
// gradients (some zero, some below the zero-gradient threshold, some facing away from the
// viewer), materials with and without a specular lobe, shininess the same whole number in every
// sample (the squaring path) or differing (lane by lane), directional and point lights, with and
// without per-light visibility (0 included: that light is skipped), every batch length. Each
// colour component must match to 1e-5 of max(1, |scalar|): a few float ulps of the sums, which
// the vector code rounds in its own order (fused multiply-adds, the vector square root).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "voxray/core/rng.h"
#include "voxray/shading/blinn_phong_batch.h"

using namespace voxray;

namespace {

Vec3f random_unit(Rng& rng) {
    for (;;) {
        const Vec3f v(2.f * rng.uniform() - 1.f, 2.f * rng.uniform() - 1.f, 2.f * rng.uniform() - 1.f);
        const float l = glm::length(v);
        if (l > 0.1f && l <= 1.f) return v / l;
    }
}

struct LightSet {
    const char* name;
    std::vector<Light> lights;
};

std::vector<LightSet> light_sets(Rng& rng) {
    Light head;
    head.direction = random_unit(rng);
    Light sun;
    sun.direction = random_unit(rng);
    sun.color = Vec3f(1.f, 0.9f, 0.7f);
    sun.intensity = 2.f;
    Light lamp;
    lamp.type = LightType::point;
    lamp.position = Vec3f(3.f, -2.f, 5.f);
    lamp.color = Vec3f(0.5f, 0.6f, 1.f);
    Light lamp2 = lamp;
    lamp2.position = Vec3f(-4.f, 1.f, -2.f);
    return {{"headlight", {head}}, {"directional+point", {sun, lamp}}, {"three", {head, lamp, lamp2}}};
}

Material random_material(Rng& rng, bool uniform_shininess) {
    Material m;
    m.color = Vec3f(rng.uniform(), rng.uniform(), rng.uniform());
    m.ambient = 0.3f * rng.uniform();
    m.diffuse = rng.uniform();
    m.specular = rng.uniform() < 0.2f ? 0.f : rng.uniform();
    m.shininess = uniform_shininess ? 10.f : (rng.uniform() < 0.5f ? 1.f + 60.f * rng.uniform() : float(int(40.f * rng.uniform())));
    return m;
}

}  // namespace

TEST(BlinnPhongBatch, MatchesTheScalarShadingSampleBySample) {
    Rng rng(20261224, 3, 0);
    constexpr int N = BlinnPhongBatch::kCapacity;
    const float zero_gradient = 1e-3f;
    double worst = 0.0;
    int flat = 0, skipped_lights = 0, compared = 0;
    for (const LightSet& set : light_sets(rng))
        for (int shadows = 0; shadows < 2; ++shadows)
            for (int uniform = 0; uniform < 2; ++uniform)
                for (int n = 1; n <= N; ++n)
                    for (int round = 0; round < 20; ++round) {
                        ShadingContext ctx{random_unit(rng), set.lights.data(), int(set.lights.size()), Vec3f(0.1f, 0.2f, 0.15f)};
                        ctx.white = Vec3f(0.9f, 1.f, 1.1f);
                        BlinnPhongBatch b;
                        b.has_visibility = shadows != 0;
                        std::vector<Material> materials(N);
                        std::vector<Vec3f> gradients(N), positions(N);
                        for (int i = 0; i < N; ++i) {
                            materials[i] = random_material(rng, uniform != 0);
                            const float kind = rng.uniform();
                            const float scale = kind < 0.1f ? 0.f : kind < 0.2f ? 0.5f * zero_gradient : 100.f * rng.uniform() + 0.01f;
                            gradients[i] = random_unit(rng) * scale;
                            positions[i] = Vec3f(rng.uniform(), rng.uniform(), rng.uniform()) * 2.f - 1.f;
                            b.gx[i] = gradients[i].x, b.gy[i] = gradients[i].y, b.gz[i] = gradients[i].z;
                            b.px[i] = positions[i].x, b.py[i] = positions[i].y, b.pz[i] = positions[i].z;
                            b.material.set(i, materials[i]);
                            for (size_t l = 0; l < set.lights.size(); ++l) {
                                const float u = rng.uniform();
                                b.visibility[l][i] = u < 0.25f ? 0.f : u < 0.5f ? 1.f : rng.uniform();
                            }
                        }
                        shade_blinn_phong_batch(b, n, zero_gradient, ctx);
                        for (int i = 0; i < n; ++i) {
                            float vis[BlinnPhongBatch::kMaxLights];
                            for (size_t l = 0; l < set.lights.size(); ++l) {
                                vis[l] = b.visibility[l][i];
                                skipped_lights += shadows && vis[l] == 0.f;
                            }
                            ShadingContext c = ctx;
                            c.visibility = shadows ? vis : nullptr;
                            const Vec3f want = shade_blinn_phong(materials[i], gradients[i], zero_gradient, positions[i], c);
                            flat += !(glm::length(gradients[i]) > zero_gradient);
                            const Vec3f got = b.color(i);
                            for (int k = 0; k < 3; ++k) {
                                const double err = std::abs(double(got[k]) - double(want[k])) / std::max(1.0, std::abs(double(want[k])));
                                worst = std::max(worst, err);
                                ++compared;
                                ASSERT_LE(err, 1e-5) << set.name << (shadows ? " shadows" : "") << (uniform ? " uniform" : " mixed")
                                                     << " n=" << n << " sample " << i << " component " << k << ": " << got[k]
                                                     << " vs " << want[k];
                            }
                        }
                    }
    EXPECT_GT(flat, 100);            // the zero-gradient branch was exercised
    EXPECT_GT(skipped_lights, 100);  // and lights in shadow
    std::printf("BlinnPhongBatch: %d components, worst relative difference %.3g\n", compared, worst);
}
