// The ray caster against the analytic sphere: silhouette radius, Lambert shading, skipping
// equivalence, and determinism across thread counts.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "test_volumes.h"
#include "voxray/camera/camera.h"
#include "voxray/core/rng.h"
#include "voxray/integrator/integrator.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

constexpr double kRadius = 20.0;  // mm
constexpr int kImage = 128;
constexpr double kViewHeight = 64.0;  // mm across the image: 0.5 mm per pixel

// An orthographic view down -z of an opaque-at-the-isosurface sphere lit by a headlight with a
// purely diffuse white material: the image is cos(angle between normal and view).
SceneDesc sphere_scene() {
    SceneDesc d;
    d.path = "<test>";
    d.film.width = d.film.height = kImage;
    d.film.transparent = true;  // alpha stays coverage
    d.camera.projection = Projection::orthographic;
    d.camera.position = Vec3d(0, 0, 100);
    d.camera.look_at = Vec3d(0.0);
    d.camera.up = Vec3d(0, 1, 0);
    d.camera.view_height = kViewHeight;
    d.camera_auto = false;
    VolumeDesc v;
    v.name = "sphere";
    v.step = 0.25f;
    v.opacity = LinearOpacity({{0.f, 0.f, 0.f}, {45.f, 0.f, 0.f}, {50.f, 1.f, 0.f}, {100.f, 1.f, 0.f}});
    const Material white{Vec3f(1.f), 0.f, 1.f, 0.f, 1.f};
    v.material = LinearMaterial({{0.f, white, 0.f}, {100.f, white, 0.f}});
    d.volumes.push_back(v);
    Light head;
    head.headlight = true;
    d.lights.push_back(head);
    return d;
}

Film render_film(const RenderScene& scene, int threads = 0) {
    Film film(scene.desc.film.width, scene.desc.film.height, AovSet{true, true, true});
    RenderOptions o;
    o.quiet = true;
    o.threads = threads;
    render(scene, film, o);
    return film;
}

// The scene the batched-against-point-by-point tests render: the sphere of `type` voxels seen in
// perspective through a translucent shell, with `adjust` applied to its volume.
template <class Adjust>
Film render_translucent_sphere(VoxelType type, Adjust&& adjust) {
    std::vector<Volume> vols;
    vols.push_back(test_fields::sphere_volume(48, 1.0, 15.0, 3.0, type));
    SceneDesc d = sphere_scene();
    d.volumes[0].opacity = LinearOpacity({{0.f, 0.f, 0.f}, {30.f, 0.f, 0.f}, {100.f, 0.3f, 0.f}});
    adjust(d.volumes[0]);
    d.camera.projection = Projection::perspective;
    d.camera.position = Vec3d(30, -60, 40);
    d.camera.up = Vec3d(0, 0, 1);
    RenderScene scene = build_scene(d, std::move(vols));
    return render_film(scene);
}

// How two films of the same scene differ, per pixel the largest |difference| over rgba.
struct FilmDifference {
    double worst = 0.0, sum = 0.0;  // over pixels of that per-pixel largest
    double worst_normal = 0.0;      // the normal AOV's largest |difference|
    size_t covered = 0;             // pixels of `a` with alpha > 0
    size_t depth_differs = 0;       // pixels whose AOV depth is not the same
    size_t off = 0;                 // pixels beyond `tolerance` or with another depth
};

FilmDifference compare_films(const Film& a, const Film& b, double tolerance = 1e-5) {
    FilmDifference f;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        double d = 0.0;
        for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(a.rgba[i][c] - b.rgba[i][c])));
        f.worst = std::max(f.worst, d);
        f.sum += d;
        for (int c = 0; c < 3; ++c) f.worst_normal = std::max(f.worst_normal, double(std::abs(a.normal[i][c] - b.normal[i][c])));
        f.covered += a.rgba[i].a > 0.f;
        f.depth_differs += a.depth[i] != b.depth[i];
        f.off += d > tolerance || a.depth[i] != b.depth[i];
    }
    return f;
}

}  // namespace

TEST(DvrRender, SphereSilhouetteRadiusWithinHalfAPixel) {
    std::vector<Volume> vols;
    vols.push_back(test_fields::sphere_volume(64, 1.0, kRadius, 3.0));
    RenderScene scene = build_scene(sphere_scene(), std::move(vols));
    Film film = render_film(scene);
    double covered = 0;
    for (const Vec4f& c : film.rgba) covered += c.a;  // alpha is coverage
    const double radius_px = std::sqrt(covered / kPi);
    const double expected_px = kRadius / (kViewHeight / kImage);
    // Tolerance 0.5 px: the partial-volume edge puts the iso-50 surface at r to within the
    // trilinear reconstruction error, far below a pixel.
    EXPECT_NEAR(radius_px, expected_px, 0.5) << "silhouette radius " << radius_px << " px, expected " << expected_px;
}

TEST(DvrRender, SphereShadingFollowsLambertsCosine) {
    std::vector<Volume> vols;
    vols.push_back(test_fields::sphere_volume(64, 1.0, kRadius, 3.0));
    RenderScene scene = build_scene(sphere_scene(), std::move(vols));
    Film film = render_film(scene);
    const double px = kViewHeight / kImage;
    double max_err = 0;
    int n = 0;
    for (int x = 0; x < kImage; ++x) {
        const int y = kImage / 2;
        const double u = (x + 0.5 - kImage / 2.0) * px, v = (kImage / 2.0 - y - 0.5) * px;
        const double rho = std::sqrt(u * u + v * v) / kRadius;
        if (rho > 0.9) continue;  // the rim: coverage and the edge blur dominate
        const double expected = std::sqrt(1.0 - rho * rho);  // n . l for a headlight
        const Vec4f c = film.rgba[film.pixel_index(x, y)];
        max_err = std::max(max_err, std::abs(double(c.r) - expected));
        ++n;
    }
    EXPECT_GT(n, 60);  // 72 pixels of the row lie within 0.9 r
    EXPECT_LT(max_err, 0.03) << "max |shade - cos| over the central row";
    // AOVs: the centre pixel's depth is the distance to the sphere's pole, its normal +z.
    const size_t centre = film.pixel_index(kImage / 2, kImage / 2);
    EXPECT_NEAR(film.depth[centre], 100.0 - kRadius, 0.3);
    EXPECT_GT(film.normal[centre].z, 0.99f);
    EXPECT_EQ(film.object_id[centre], 1u);
    EXPECT_EQ(film.object_id[0], 0u);
}

// Skipping never changes a pixel: the image with the finest skipping (the scan's 2^3 cells, or
// the walk's 8^3 macrocells and 4^3 cells inside them), with the macrocells alone, and with no
// skipping at all are bit-identical, and each finer level saves samples.
TEST(DvrRender, EmptySpaceSkippingChangesNothing) {
    std::vector<Volume> vols;
    vols.push_back(test_fields::sphere_volume(48, 1.0, 15.0, 3.0, VoxelType::u8));
    SceneDesc d = sphere_scene();
    d.volumes[0].opacity = LinearOpacity({{0.f, 0.f, 0.f}, {30.f, 0.f, 0.f}, {100.f, 0.3f, 0.f}});
    d.camera.projection = Projection::perspective;
    d.camera.position = Vec3d(30, -60, 40);
    d.camera.up = Vec3d(0, 0, 1);
    RenderScene scene = build_scene(d, std::move(vols));
    VolumeObject& obj = scene.volumes[0];
    auto render_counting = [&](uint64_t& samples) {
        Film film(scene.desc.film.width, scene.desc.film.height, AovSet{true, true, true});
        RenderOptions o;
        o.quiet = true;
        samples = render(scene, film, o).counters.volume_samples;
        return film;
    };
    uint64_t two_level_samples = 0, one_level_samples = 0, all_samples = 0;
    const Film two_level = render_counting(two_level_samples);
    ASSERT_FALSE(obj.fine_occupied.empty()) << "a DVR scene builds the fine level";
    size_t empty = 0, fine_empty_in_occupied = 0;
    for (uint8_t o : obj.occupied) empty += o == 0;
    for (int z = 0; z < obj.fine_cells.cells().z; ++z)
        for (int y = 0; y < obj.fine_cells.cells().y; ++y)
            for (int x = 0; x < obj.fine_cells.cells().x; ++x)
                fine_empty_in_occupied += obj.fine_occupied[obj.fine_cells.cell_index(x, y, z)] == 0 &&
                                          obj.occupied[obj.macrocells.cell_index(x / 2, y / 2, z / 2)] != 0;
    ASSERT_GT(empty, 0u) << "the test needs empty macrocells to skip";
    ASSERT_GT(fine_empty_in_occupied, 0u) << "the test needs empty fine cells inside occupied macrocells";
    // The walk over the cells (what the marcher does without the scan grid) finds the same
    // image from more samples: the points it takes in fine cells and the scan leaves out (their
    // 2^3 cells are empty) are transparent. Not bit for bit: the scan places its
    // points with fused multiply-adds, the walk as the compiler contracts o + t d or not (not in
    // the sanitizer build). An ulp of position (1.5e-5 voxel here) moves a value on the sphere's
    // 3-voxel edge by about 1e-3 and an alpha by about 5e-6: the bound is 1e-5.
    ASSERT_FALSE(obj.occupied_samples.empty()) << "a DVR scene builds the scan grid";
    obj.occupied_samples = OccupiedSamples{};
    uint64_t walk_samples = 0;
    const Film walk = render_counting(walk_samples);
    float walk_error = 0.f;
    for (size_t i = 0; i < walk.rgba.size(); ++i) 
        for (int c = 0; c < 4; ++c) walk_error = std::max(walk_error, std::abs(walk.rgba[i][c] - two_level.rgba[i][c]));
    EXPECT_LT(walk_error, 1e-5f) << "max abs difference, scan against the walk";
    EXPECT_LT(two_level_samples, walk_samples) << "the scan's smaller cells leave out transparent points";
    obj.fine_occupied.clear();  // the macrocells alone
    obj.occupied_samples = occupied_samples_of(obj);
    const Film one_level = render_counting(one_level_samples);
    std::fill(obj.occupied.begin(), obj.occupied.end(), 1);  // no skipping
    obj.occupied_samples = occupied_samples_of(obj);
    const Film full = render_counting(all_samples);
    EXPECT_LT(two_level_samples, one_level_samples);
    EXPECT_LT(one_level_samples, all_samples);
    for (size_t i = 0; i < full.rgba.size(); ++i) {
        ASSERT_EQ(two_level.rgba[i], full.rgba[i]) << "pixel " << i << ": two levels against no skipping";
        ASSERT_EQ(one_level.rgba[i], full.rgba[i]) << "pixel " << i << ": macrocells against no skipping";
        ASSERT_EQ(two_level.depth[i], full.depth[i]) << "pixel " << i;
    }
}

// A camera tile's rays scan only the spans where one scan for the whole tile finds cells any of
// them may see (integrator/tile_spans.h): each pixel must be what the ray traced alone gives, bit
// for bit, also for rays that pass a small blob between others, jittered, in perspective and
// orthographic views, and in a small image (wide tiles, a large margin). The spans must leave
// points out somewhere: the tile's rays then pass over fewer points one by one.
TEST(DvrRender, TileStartChangesNoPixel) {
    struct View {
        Projection projection;
        int image;
        Vec3d position;
    };
    const View views[] = {{Projection::perspective, 96, Vec3d(70, -90, 60)},
                          {Projection::orthographic, 64, Vec3d(0, -100, 20)},
                          {Projection::perspective, 12, Vec3d(-60, 40, 90)}};
    // Small blobs strewn through the volume, with empty space around and between them.
    std::vector<Volume> vols;
    vols.push_back(test_fields::sample_field(40, 1.0, VoxelType::u8, [](const Vec3d& p) {
        double v = 0.0;
        for (int i = 0; i < 9; ++i) {
            const Vec3d c(-14.0 + 3.5 * i, 12.0 * std::sin(1.7 * i), 10.0 * std::cos(2.3 * i));
            v = std::max(v, 100.0 * std::max(0.0, 1.0 - glm::length(p - c) / (3.0 + 0.8 * (i % 3))));
        }
        return v;
    }));
    for (const View& view : views) {
        SceneDesc d = sphere_scene();
        d.film.width = d.film.height = view.image;
        d.camera.projection = view.projection;
        d.camera.position = view.position;
        d.camera.look_at = Vec3d(0.0);
        d.camera.up = Vec3d(0, 0, 1);
        d.camera.view_height = 50.0;
        d.volumes[0].jitter = true;
        d.volumes[0].opacity = LinearOpacity({{0.f, 0.f, 0.f}, {20.f, 0.f, 0.f}, {100.f, 0.4f, 0.f}});
        std::vector<Volume> copy;
        copy.push_back(vols[0]);
        const RenderScene scene = build_scene(d, std::move(copy));
        const Camera camera(scene.camera, view.image, view.image);
        const std::unique_ptr<Integrator> integrator = make_integrator(scene, camera);
        SampleCounters tiles, alone;
        int visible = 0;
        for (int by = 0; by < view.image; by += 4)
            for (int bx = 0; bx < view.image; bx += 4) {
                RayPacket packet;
                std::vector<Rng> rngs, again;
                rngs.reserve(16), again.reserve(16);
                for (int y = by; y < by + 4; ++y)
                    for (int x = bx; x < bx + 4; ++x) {
                        const uint64_t pixel = uint64_t(y) * uint64_t(view.image) + uint64_t(x);
                        rngs.emplace_back(3, pixel, 0);
                        again.emplace_back(3, pixel, 0);
                        packet.rays[packet.count] = camera.generate(float(x) + 0.5f, float(y) + 0.5f);
                        packet.rngs[packet.count] = &rngs.back();
                        ++packet.count;
                    }
                PixelSample out[RayPacket::kSize];
                integrator->trace_packet(packet, out, tiles);
                for (int i = 0; i < packet.count; ++i) {
                    const PixelSample one = integrator->trace(packet.rays[i], again[size_t(i)], alone);
                    ASSERT_EQ(out[i].rgba, one.rgba) << "image " << view.image << ", tile " << bx << " " << by << ", ray " << i;
                    ASSERT_EQ(out[i].depth, one.depth) << "image " << view.image << ", tile " << bx << " " << by << ", ray " << i;
                    visible += one.rgba.a > 0.f ? 1 : 0;
                }
            }
        EXPECT_GT(visible, view.image * view.image / 30) << "image " << view.image << ": the blobs are in view";
        EXPECT_EQ(tiles.volume_samples, alone.volume_samples) << "image " << view.image;
        if (view.image > 12) EXPECT_LT(tiles.skipped_cells, alone.skipped_cells) << "image " << view.image << ": no tile started late";
    }
}

TEST(DvrRender, SameImageWhateverTheThreadCount) {
    std::vector<Volume> vols;
    vols.push_back(test_fields::sphere_volume(40, 1.0, 12.0, 3.0, VoxelType::u16));
    SceneDesc d = sphere_scene();
    d.film.spp = 4;
    d.volumes[0].jitter = true;
    d.volumes[0].opacity = LinearOpacity({{0.f, 0.f, 0.f}, {20.f, 0.f, 0.f}, {100.f, 0.2f, 0.f}});
    RenderScene scene = build_scene(d, std::move(vols));
    Film one = render_film(scene, 1);
    Film two = render_film(scene, 2);
    for (size_t i = 0; i < one.rgba.size(); ++i) ASSERT_EQ(one.rgba[i], two.rgba[i]) << "pixel " << i;
}

TEST(DvrRender, CameraInsideTheVolumeStillComposites) {
    std::vector<Volume> vols;
    vols.push_back(test_fields::sample_field(16, 1.0, VoxelType::f32, [](const Vec3d&) { return 100.0; }));
    SceneDesc d = sphere_scene();
    d.camera.projection = Projection::perspective;
    d.camera.position = Vec3d(0.0);
    d.camera.look_at = Vec3d(0, 0, -1);
    d.volumes[0].opacity = LinearOpacity({{0.f, 0.f, 0.f}, {100.f, 0.1f, 0.f}});
    RenderScene scene = build_scene(d, std::move(vols));
    Film film = render_film(scene);
    // Through 7.5 mm of alpha 0.1 per voxel: 1 - 0.9^7.5 = 0.546 (on the optical axis).
    const float a = film.rgba[film.pixel_index(kImage / 2, kImage / 2)].a;
    EXPECT_NEAR(a, 1.0 - std::pow(0.9, 7.5), 0.02);
}

// Unshaded batches (queued visible samples, SIMD materials) against the point-by-point path:
// the same values stored as u32, which the SIMD kernels do not take. rgba within 1e-5, the AOV
// depth exact.
TEST(DvrRender, UnshadedBatchesMatchThePointByPointPath) {
    auto render_as = [&](VoxelType type) {
        return render_translucent_sphere(type, [](VolumeDesc& v) {
            v.shading = false;
            MaterialPoint dark, bright;
            dark.material.color = Vec3f(0.2f, 0.3f, 0.9f);
            bright.value = 100.f;
            bright.material.color = Vec3f(1.f, 0.8f, 0.1f);
            bright.p = 0.3f;
            v.material = LinearMaterial({dark, bright});
        });
    };
    const FilmDifference f = compare_films(render_as(VoxelType::u8), render_as(VoxelType::u32));
    EXPECT_GT(f.covered, 2000u) << "the sphere covers the image's centre";
    EXPECT_EQ(f.depth_differs, 0u) << "pixels with another AOV depth";
    EXPECT_LE(f.worst, 1e-5) << "max |rgba difference|";
}

// Shaded batches take their gradients from the SIMD kernels (volume/gradient_batch.h: central,
// Sobel and intermediate differences); with the gradient cache the same blended voxel gradients
// come point by point from the precomputed ones. Both are the same sum in another order, so the
// images agree to float rounding: max |difference| 1e-5 in every channel, the AOV depth exactly
// (the same sample crosses the threshold) and the normals to 1e-5.
TEST(DvrRender, ShadedBatchesMatchThePointByPointPath) {
    for (GradientEstimator estimator : {GradientEstimator::central, GradientEstimator::sobel, GradientEstimator::intermediate})
    for (VoxelType type : {VoxelType::u8, VoxelType::u16}) {
        const std::string what = std::string(voxel_type_name(type)) + ", estimator " + std::to_string(int(estimator));
        auto render_with = [&](bool cache) {
            return render_translucent_sphere(type, [&](VolumeDesc& v) {
                v.sampling.gradient_cache = cache;
                v.sampling.gradient = estimator;
            });
        };
        const FilmDifference f = compare_films(render_with(false), render_with(true));
        EXPECT_GT(f.covered, 2000u) << "the sphere covers the image's centre";
        EXPECT_EQ(f.depth_differs, 0u) << what << ": pixels with another AOV depth";
        EXPECT_LE(f.worst, 1e-5) << what << ": max |rgba difference|";
        EXPECT_LE(f.worst_normal, 1e-5) << what << ": max |normal difference|";
    }
}

// The cubic filters' value batches (volume/value_batch.h: TricubicBatch) and nearest's (the
// Sampler lane by lane) against the point-by-point path: the same values stored as u32, which
// no kernel takes. Shaded, so the queue's SIMD gradients run on the cubic values' samples too.
// rgba within 1e-5, the AOV depth exact (the same sample crosses the threshold).
TEST(DvrRender, CubicAndNearestValueBatchesMatchThePointByPointPath) {
    struct Case {
        Reconstruction filter;
        bool prefilter;
    };
    for (const Case c : {Case{Reconstruction::tricubic_bspline, false}, Case{Reconstruction::tricubic_bspline, true},
                         Case{Reconstruction::catmull_rom, false}, Case{Reconstruction::nearest, false}}) {
        const std::string what = std::string(name_of(c.filter)) + (c.prefilter ? " prefiltered" : "");
        auto render_as = [&](VoxelType type) {
            return render_translucent_sphere(type, [&](VolumeDesc& v) {
                v.sampling.reconstruction = c.filter;
                v.sampling.prefilter = c.prefilter;
            });
        };
        const FilmDifference f = compare_films(render_as(VoxelType::u8), render_as(VoxelType::u32));
        // Natively (FMA contraction on both sides) the kernel's values are the Sampler's bit for
        // bit, so every pixel agrees within 1e-5 and every depth exactly. A build without FMA
        // contraction (portable, the sanitizer build) rounds the Sampler's cubic sums
        // differently (TricubicBatch.* holds the values within 2^-18 of the largest), and an ulp
        // can move a value into an opacity-table bin that is evaluated exactly (within 2e-5 of
        // the table) or an opacity across the termination or AOV threshold (one sample's share,
        // a depth step): 11-25 % of the pixels beyond 1e-5 there, the worst 0.07. There only the
        // mean difference is held tight.
        EXPECT_GT(f.covered, 2000u) << what << ": the sphere covers the image's centre";
        const size_t covered = f.covered, off = f.off;
        const double worst = f.worst, mean = f.sum / double(std::max<size_t>(covered, 1));
#ifdef __FMA__
        EXPECT_LE(worst, 1e-5) << what << ": max |rgba difference|";
        EXPECT_EQ(off, 0u) << what << ": " << off << " of " << covered << " pixels beyond 1e-5 or with another depth";
#else
        EXPECT_LE(worst, 0.1) << what << ": max |rgba difference|";
        EXPECT_LE(mean, 2e-3) << what << ": mean |rgba difference| over the covered pixels (" << off << " of " << covered
                              << " beyond 1e-5 or with another depth)";
#endif
    }
}
