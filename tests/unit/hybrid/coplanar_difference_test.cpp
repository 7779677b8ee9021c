// The rendered coplanar difference (issue 4): a block minus a pocket whose top face lies on the
// block's top face, minus a through hole whose caps lie on both faces, and minus a corner step.
// The operands are placed by transforms, so each coplanar face is computed by a different
// formula and rounds differently -- the case that speckles without the span epsilon: with
// CsgSolid::epsilon() forced to 0 this render has 64 stray pixels, with it none. Every pixel's depth
// is checked against the closed-form first hit computed in double precision; a speckle (a
// pixel where rounding let the coplanar face of the block or the pocket's floor through) is a
// stray pixel, and there must be none.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "voxray/camera/camera.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

const char* kScene = R"(
[film]
width = 160
height = 120
[camera]
position = [34, -52, 61]
look_at = [0, 0, 3]
fov = 40
[[light]]
type = "directional"
direction = [-0.3, 0.4, -1]
[[csg]]
name = "block"
[csg.tree]
op = "difference"
children = [
  { primitive = "box", min = [-20, -20, 0], max = [20, 20, 10.1] },
  { primitive = "box", min = [-1, -1, -1], max = [1, 1, 1], scale = [8, 8, 3.05], translate = [0, 0, 7.05] },
  { primitive = "cylinder", p0 = [13, 13, 0], p1 = [13, 13, 10.1], radius = 4 },
  { primitive = "box", min = [-4, -4, -2], max = [4, 4, 2], rotate = [0, 0, 90], translate = [-16, 16, 8.1] },
]
)";

struct Interval {
    double t0 = 1, t1 = 0;  // empty when t0 >= t1
    bool contains(double t) const { return t >= t0 && t < t1; }
};

Interval slab(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi) {
    double t0 = -1e300, t1 = 1e300;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return {};
            continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    }
    return {t0, t1};
}

// The z-aligned cylinder at (cx, cy), radius r, z in [z0, z1].
Interval cylinder(const glm::dvec3& o, const glm::dvec3& d, double cx, double cy, double r, double z0, double z1) {
    const double ox = o.x - cx, oy = o.y - cy;
    const double a = d.x * d.x + d.y * d.y, b = ox * d.x + oy * d.y, c = ox * ox + oy * oy - r * r;
    const double disc = b * b - a * c;
    if (a == 0.0 || disc <= 0.0) return {};
    const double s = std::sqrt(disc);
    Interval side{(-b - s) / a, (-b + s) / a};
    const Interval caps = slab(o, d, {-1e9, -1e9, z0}, {1e9, 1e9, z1});
    return {std::max(side.t0, caps.t0), std::min(side.t1, caps.t1)};
}

// The first t in the block not inside any subtracted operand; nullopt when the ray misses.
std::optional<double> first_hit(const glm::dvec3& o, const glm::dvec3& d) {
    // The faces the scene means to be coplanar share one constant here.
    const double top = 10.1;
    const Interval block = slab(o, d, {-20, -20, 0}, {20, 20, top});
    const Interval cut[3] = {slab(o, d, {-8, -8, 4}, {8, 8, top}), cylinder(o, d, 13, 13, 4, 0, top),
                             slab(o, d, {-20, 12, 6.1}, {-12, 20, top})};
    if (block.t0 >= block.t1) return std::nullopt;
    double t = block.t0;
    for (bool moved = true; moved;) {
        moved = false;
        for (const Interval& c : cut)
            if (c.contains(t)) t = c.t1, moved = true;
    }
    if (t >= block.t1) return std::nullopt;
    return t;
}

TEST(CoplanarDifference, RenderHasNoStrayPixels) {
    const SceneDesc desc = parse_scene(kScene, "coplanar.toml");
    RenderScene scene = build_scene(desc, std::vector<Volume>{});
    AovSet aovs;
    aovs.depth = true;
    Film film(desc.film.width, desc.film.height, aovs);
    RenderOptions options;
    options.quiet = true;
    render(scene, film, options);

    const Camera camera(desc.camera, film.width(), film.height());
    int judged = 0, hits = 0, ambiguous = 0, stray = 0, on_coplanar_faces = 0;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const Ray ray = camera.generate(float(x) + 0.5f, float(y) + 0.5f);
            const glm::dvec3 o(ray.origin), d(ray.dir);
            const std::optional<double> truth = first_hit(o, d);
            // Rays within a hair of an edge may go either way in float: judge only pixels
            // whose neighbourhood (+-0.02 pixel) agrees on the face hit.
            bool stable = true;
            for (float e : {-0.02f, 0.02f}) {
                const Ray r2 = camera.generate(float(x) + 0.5f + e, float(y) + 0.5f + e);
                const std::optional<double> t2 = first_hit(glm::dvec3(r2.origin), glm::dvec3(r2.dir));
                if (bool(t2) != bool(truth) || (truth && std::abs(*t2 - *truth) > 0.05)) stable = false;
            }
            if (!stable) {
                ++ambiguous;
                continue;
            }
            ++judged;
            const float depth = film.depth[film.pixel_index(x, y)];
            if (truth) {
                ++hits;
                const double z = o.z + *truth * d.z;
                if (std::abs(z - 10.1) < 1e-6 || std::abs(z - 4.0) < 1e-6 || std::abs(z - 6.1) < 1e-6) ++on_coplanar_faces;
            }
            const bool ok = truth ? std::abs(double(depth) - *truth) <= 1e-4 * *truth : !std::isfinite(depth);
            if (!ok) {
                if (stray < 5)
                    std::printf("stray pixel (%d, %d): depth %.6f, expected %s\n", x, y, depth,
                                truth ? std::to_string(*truth).c_str() : "no hit");
                ++stray;
            }
        }
    std::printf("coplanar difference %dx%d: %d pixels judged, %d on the solid (%d on faces at the coplanar heights), "
                "%d near edges skipped, %d stray\n",
                film.width(), film.height(), judged, hits, on_coplanar_faces, ambiguous, stray);
    EXPECT_GT(on_coplanar_faces, hits / 3);
    EXPECT_LT(ambiguous, judged / 20);
    EXPECT_EQ(stray, 0);
}

}  // namespace
