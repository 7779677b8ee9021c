// What the path tracer takes from the scene as the ray caster does -- clip planes of the volume
// and scene-wide clips, multifield opacity from another grid, closed dielectrics with the medium
// going on inside, surface-like scattering -- each against a closed form; and every example
// scene renders in path mode, or is refused with a message naming why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "path_test_util.h"

using namespace voxray;
using namespace voxray::test_path;
namespace fs = std::filesystem;

namespace {

constexpr double kSigmas = 4.0;

// 8 x 8 pixels of an orthographic camera 8 mm wide looking down -z, in a sky of radiance 1.
const std::string kTopDownInASky = "[film]\nwidth = 8\nheight = 8\n"
    "[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 100]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\nview_height = 8\n"
    "[render]\nmode = \"path\"\n"
    "[[light]]\ntype = \"environment\"\nintensity = 1\n";

// An absorbing slab z in [-5, 5] (61 x 61 x 11 voxels of 1 mm, sigma_t = 0.1 per mm) seen from
// above by an orthographic camera 8 mm wide, in a sky of radiance 1: L = exp(-1) where the whole
// slab is crossed. `extra` goes into the [[volume]] table (before its sub-tables), `more` after.
std::string slab(const std::string& extra, const std::string& more = "") {
    return kTopDownInASky + "[[volume]]\n" + extra + "\n[volume.phantom]\nkind = \"sphere\"\ndims = [61, 61, 11]\nbackground = 1\nmaterial = 1\n"
           "[volume.medium]\nsigma_t = [{ value = 0, sigma_t = 0.1 }]\nalbedo = [0, 0, 0]\n" + more;
}

void expect_transmittance(const PathRig& rig, int x, int y, double expected, const std::string& what) {
    const Estimate e = rig.pixel(x, y, 4000, 1);
    EXPECT_NEAR(e.mean, expected, kSigmas * e.stderr_ + 1e-6) << what << " at pixel " << x << ", " << y;
}

}  // namespace

TEST(PathSceneFeatures, VolumeClipPlaneAndSceneClipRemoveTheMedium) {
    // The volume's clip plane cuts z > 0 away: half the slab, L = exp(-0.5).
    const PathRig clipped(slab("clip = [{ point = [0, 0, 0], normal = [0, 0, 1] }]"));
    expect_transmittance(clipped, 4, 4, std::exp(-0.5), "volume clip plane");
    // A scene [[clip]] box removes the medium in x < 0 only (image left half).
    const PathRig boxed(slab("", "[[clip]]\nshape = \"box\"\nmin = [-50, -50, -50]\nmax = [0, 50, 50]\n"));
    expect_transmittance(boxed, 1, 4, 1.0, "inside the clip box");
    expect_transmittance(boxed, 6, 4, std::exp(-1.0), "outside the clip box");
}

TEST(PathSceneFeatures, OpacityFromAFieldOnAnotherGrid) {
    // The drawn volume's own values are 0; the opacity reads a [[field]] of value 200 on its own
    // coarser, shifted grid covering the slab, classified alpha 0.1 per 2 mm: sigma_t =
    // -ln(0.9)/2 per mm, L = 0.9^(10/2).
    const std::string text =
        kTopDownInASky + "[[volume]]\nname = \"drawn\"\nopacity_unit_distance = 2.0\n"
        "[volume.phantom]\nkind = \"sphere\"\ndims = [61, 61, 11]\nbackground = 0\nmaterial = 0\n"
        "[volume.opacity]\nfield = \"density\"\npoints = [{ value = 0, alpha = 0 }, { value = 100, alpha = 0.1 }, { value = 255, alpha = 0.1 }]\n"
        "[volume.material]\npoints = [{ value = 0, color = [0, 0, 0] }, { value = 255, color = [0, 0, 0] }]\n"
        "[[field]]\nname = \"density\"\ntranslate = [0.3, -0.2, 0]\n"
        "[field.phantom]\nkind = \"sphere\"\ndims = [40, 40, 8]\nspacing = 2\nbackground = 200\nmaterial = 200\n";
    const PathRig rig(text);
    expect_transmittance(rig, 4, 4, std::pow(0.9, 5.0), "opacity field");
}

TEST(PathSceneFeatures, IndexMatchedGlassLeavesTheMediumAsItIs) {
    // A closed glass sphere of ior 1 inside the absorbing slab: the medium goes on inside it
    // (the nesting rule), so the transmittance through it is the slab's.
    const PathRig rig(slab("", "[[csg]]\n[csg.material]\nmodel = \"dielectric\"\nior = 1.0\nroughness = 0\ncolor = [1, 1, 1]\n"
                              "[csg.tree]\nprimitive = \"sphere\"\nradius = 3\n"));
    expect_transmittance(rig, 4, 4, std::exp(-1.0), "through the glass sphere");
}

TEST(PathSceneFeatures, SurfaceLikeScatteringConservesEnergyWithAWhiteDiffuseLobe) {
    // A blurred sphere phantom of albedo 1 whose boundary scatters like a surface (a white
    // Lambertian lobe: surface_specular = 0) in a uniform sky: a furnace, every pixel the sky.
    const std::string text =
        "[film]\nwidth = 8\nheight = 8\n"
        "[camera]\nposition = [0, -120, 20]\nlook_at = [0, 0, 0]\nfov = 20\n"
        "[render]\nmode = \"path\"\n[render.path]\nmax_depth = 1000\n"
        "[[light]]\ntype = \"environment\"\nintensity = 0.5\n"
        "[[volume]]\n[volume.phantom]\nkind = \"sphere\"\ndims = 40\nblur = 2\n"
        "[volume.medium]\nsigma_t = [{ value = 0, sigma_t = 0 }, { value = 255, sigma_t = 0.5 }]\nalbedo = [1, 1, 1]\n"
        "surface_scattering = 50\nsurface_specular = 0\n";
    const PathRig rig(text);
    for (int y = 1; y < 8; y += 2)
        for (int x = 1; x < 8; x += 2) {
            const Estimate e = rig.pixel(x, y, 800, 0);
            EXPECT_NEAR(e.mean, 0.5, kSigmas * e.stderr_ + 1e-6) << "pixel " << x << ", " << y;
        }
    // And it is in use: the same scene without it differs (a check that the lobe is taken).
    EXPECT_NE(rig.sample(4, 4, 3).rgba, PathRig(text, {"volume.medium.surface_scattering=0"}).sample(4, 4, 3).rgba);
}

TEST(PathSceneFeatures, AVolumeOnlySceneBuildsNoBvh) {
    const PathRig rig(slab(""));
    EXPECT_TRUE(rig.scene.surfaces.empty());
    EXPECT_EQ(rig.scene.surfaces.embree_scene(), nullptr);
}

TEST(PathSceneFeatures, EveryExampleSceneRendersOrIsRefusedWithAReason) {
    // Path-tracing every example scene at 12 x 9, 1 spp: the path tracer reads what the ray
    // caster reads; what it does not do yet is refused by name.
    const std::string dir = std::string(VOXRAY_SOURCE_DIR) + "/scenes";
    int rendered = 0, refused = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".toml") continue;
        const std::string file = entry.path().string(), name = entry.path().filename().string();
        const std::string text = [&] {
            std::ifstream in(file);
            return std::string(std::istreambuf_iterator<char>(in), {});
        }();
        if (text.find("[mill]") != std::string::npos) continue;  // voxray mill's, not render's
        if (text.find("../../shared/data") != std::string::npos && !fs::exists(dir + "/../../shared/data")) continue;
        try {
            const SceneDesc desc = load_scene_file(file, {"render.mode=\"path\"", "film.width=12", "film.height=9", "film.spp=1"});
            const PathRig rig(desc);
            const Film film = rig.render();
            for (const Vec4f& p : film.rgba) ASSERT_TRUE(std::isfinite(p.r + p.g + p.b + p.a)) << name;
            ++rendered;
        } catch (const Error& e) {
            const std::string m = e.what();
            const bool known = m.find("spectral and XYZ paths are not implemented yet") != std::string::npos ||
                               m.find("drawn by [render] mode = \"two_level\"") != std::string::npos;
            EXPECT_TRUE(known) << name << ": " << m;
            ++refused;
        }
    }
    EXPECT_GE(rendered, 12);
    std::printf("%d example scenes path traced, %d refused with a reason\n", rendered, refused);
}

TEST(PathSceneFeatures, AnalyticTrackingWhereItAppliesAndARefusalWhereItCannot) {
    // Pre-classified and trilinear: "auto" inverts the exact optical depth, so the camera ray's
    // stratified first number decides its flight. 64 samples of a base-2 (0, m, 1)-sequence
    // put one number in each 1/64 of [0, 1): the fraction passing the slab is exp(-1) to
    // within 1/64, where independent flights would scatter by sqrt(T (1 - T) / 64) = 0.06.
    const std::string pre = "classification = \"pre\"\n";
    const PathRig analytic(slab("", pre));
    for (int y = 1; y < 8; y += 3)
        for (int x = 1; x < 8; x += 3)
            EXPECT_NEAR(analytic.pixel(x, y, 64, 1).mean, std::exp(-1.0), 1.0 / 64 + 1e-6) << "pixel " << x << ", " << y;
    // "delta" keeps null collisions: the same mean, with noise.
    const PathRig delta(slab("", pre + "tracking = \"delta\"\n"));
    const Estimate d = delta.pixel(4, 4, 4000, 1);
    EXPECT_NEAR(d.mean, std::exp(-1.0), kSigmas * d.stderr_);
    EXPECT_GT(d.stderr_, 1e-3);
    // Asked for with a cubic filter, it is refused by name.
    try {
        const PathRig cubic(slab("reconstruction = \"catmull-rom\"", pre + "tracking = \"analytic\"\n"));
        ADD_FAILURE() << "analytic tracking with a Catmull-Rom filter was accepted";
    } catch (const Error& err) {
        EXPECT_NE(std::string(err.what()).find("needs the volume reconstructed trilinearly"), std::string::npos) << err.what();
    }
}
