// The SIMD linear material classification against LinearMaterial itself, value by value: random
// transfer functions of 2 to 8 control points with random transition parameters p (0 and 1
// included: a hard step and a segment held at its first point), values below, inside and above
// the range, exactly on the control points and on the transitions, NaN, every batch length.
// Every field must match to 1e-6 of max(1, |scalar|) (the weight's division and the mix round
// as in the scalar code; fused multiply-adds may differ by an ulp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "voxray/classify/linear_material_batch.h"
#include "voxray/core/rng.h"

using namespace voxray;

namespace {

LinearMaterial random_material(Rng& rng, int points) {
    std::vector<MaterialPoint> p;
    float value = 100.f * rng.uniform() - 50.f;
    for (int i = 0; i < points; ++i) {
        MaterialPoint m;
        m.value = value;
        value += 0.5f + 40.f * rng.uniform();
        const float u = rng.uniform();
        m.p = u < 0.15f ? 0.f : u < 0.3f ? 1.f : rng.uniform();
        m.material = Material{Vec3f(rng.uniform(), rng.uniform(), rng.uniform()), rng.uniform(), rng.uniform(), rng.uniform(),
                              1.f + 99.f * rng.uniform()};
        p.push_back(m);
    }
    return LinearMaterial(std::move(p));
}

float random_value(Rng& rng, const LinearMaterial& m) {
    const std::vector<MaterialPoint>& p = m.points();
    const float lo = p.front().value, hi = p.back().value;
    const float u = rng.uniform();
    const size_t k = size_t(rng.uniform() * float(p.size() - 1));
    if (u < 0.1f) return p[k].value;                                                        // on a point
    if (u < 0.2f) return p[k].value + p[k].p * (p[k + 1].value - p[k].value);              // on a transition
    if (u < 0.25f) return lo - 1.f - 10.f * rng.uniform();                                  // below
    if (u < 0.3f) return hi + 1.f + 10.f * rng.uniform();                                   // above
    if (u < 0.31f) return std::numeric_limits<float>::quiet_NaN();
    return lo + (hi - lo) * rng.uniform();
}

}  // namespace

TEST(LinearMaterialBatch, MatchesLinearMaterialValueByValue) {
    Rng rng(20261224, 7, 0);
    constexpr int N = LinearMaterialBatch::kCapacity;
    double worst = 0.0;
    int outside = 0, mixed = 0;
    for (int points = 2; points <= 8; ++points)
        for (int tf = 0; tf < 20; ++tf) {
            const LinearMaterial material = random_material(rng, points);
            const LinearMaterialBatch batch(material);
            ASSERT_TRUE(batch.supported());
            for (int n = 1; n <= N; ++n) {
                alignas(64) float f[N];
                for (float& x : f) x = random_value(rng, material);
                MaterialLanes out;
                batch(f, n, out);
                for (int i = 0; i < n; ++i) {
                    const Material want = material(f[i]);
                    const Material got = out.get(i);
                    outside += !(f[i] >= material.points().front().value && f[i] <= material.points().back().value);
                    mixed += want.color != material.points()[0].material.color;
                    const float w[7] = {want.color.r, want.color.g, want.color.b, want.ambient, want.diffuse, want.specular, want.shininess};
                    const float g[7] = {got.color.r, got.color.g, got.color.b, got.ambient, got.diffuse, got.specular, got.shininess};
                    for (int k = 0; k < 7; ++k) {
                        const double err = std::abs(double(g[k]) - double(w[k])) / std::max(1.0, std::abs(double(w[k])));
                        worst = std::max(worst, err);
                        ASSERT_LE(err, 1e-6) << points << " points, tf " << tf << ", n=" << n << ", f=" << f[i] << ", field " << k
                                             << ": " << g[k] << " vs " << w[k];
                    }
                }
            }
        }
    EXPECT_GT(outside, 100);  // the zero material outside the range was exercised
    EXPECT_GT(mixed, 1000);
    std::printf("LinearMaterialBatch: worst relative difference %.3g\n", worst);
}

TEST(LinearMaterialBatch, RefusesColoursInterpolatedInLuv) {
    MaterialPoint red, blue;
    red.material.color = Vec3f(1.f, 0.f, 0.f);
    blue.value = 1.f;
    blue.material.color = Vec3f(0.f, 0.f, 1.f);
    LinearMaterial m({red, blue});
    EXPECT_TRUE(LinearMaterialBatch(m).supported());
    m.interpolate_colour_in_luv();
    EXPECT_FALSE(LinearMaterialBatch(m).supported());
}
