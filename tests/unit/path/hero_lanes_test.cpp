// The fourth lane of a hero path (src/integrator/path/hero_lanes.h): the path tracer reads it
// from a second palette, so every colour the path meets -- light samples and emitters, surface
// colours, a named metal's index, per-vertex colour maps, the medium's albedo, a coloured
// absorber's transmittance, the background -- has a second code path for it. Evaluated at the
// wavelength of lane 0 (or lane 1), the fourth lane must equal that lane bit for bit in every
// pixel: the same paths, the same numbers, the same arithmetic per lane. The output matrix
// routes lane 0 to R, lane 3 to G and lane 1 to B so the lanes can be read off the film.
#include <gtest/gtest.h>

#include "../colour/filter_slab.h"
#include "integrator/path/hero_lanes.h"
#include "integrator/path/path_integrator.h"
#include "integrator/render_pass.h"
#include "path_test_util.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/scene/spectral_palette.h"

using namespace voxray;

namespace {

std::string source(const std::string& rel) { return std::string(VOXRAY_SOURCE_DIR) + "/" + rel; }

// Surfaces: a rough gold sphere, a plastic one, a floor coloured per vertex by a scalar map;
// a coloured sphere light, a sun and a coloured sky.
const char* kSurfaces = R"(
[film]
width = 24
height = 24
colour = "spectral"
[camera]
position = [0, -70, 30]
look_at = [0, 0, 0]
fov = 40
[render]
mode = "path"
[[csg]]
name = "gold"
material = { model = "conductor", metal = "gold", roughness = 0.3 }
tree = { primitive = "sphere", center = [-9, 0, 8], radius = 8 }
[[csg]]
name = "plastic"
material = { model = "plastic", color = [0.2, 0.6, 0.9], roughness = 0.2 }
tree = { primitive = "sphere", center = [9, 0, 8], radius = 8 }
[[light]]
type = "sphere"
position = [0, -20, 50]
radius = 5
color = [1.0, 0.6, 0.3]
intensity = 6
[[light]]
type = "directional"
direction = [0.3, 0.5, -0.8]
intensity = 2
[[light]]
type = "environment"
color = [0.4, 0.6, 1.0]
intensity = 0.3
)";

RenderScene surfaces_scene() {
    SceneDesc desc = parse_scene(kSurfaces, "lanes.toml");
    auto quad = std::make_shared<TriangleMesh>();
    quad->positions = {{-40.f, -40.f, 0.f}, {40.f, -40.f, 0.f}, {40.f, 40.f, 0.f}, {-40.f, 40.f, 0.f}};
    quad->triangles = {{0, 1, 2}, {0, 2, 3}};
    MeshDesc m;
    m.name = "floor";
    m.file = "<memory>";
    m.mesh = quad;
    m.vertex_scalar = std::make_shared<std::vector<float>>(std::vector<float>{-1.f, 1.f, 1.f, -1.f});
    m.material.model = SurfaceModel::lambertian;
    ColorByDesc c;
    c.scalar = "x";
    c.lo = -1.f, c.hi = 1.f;
    m.color_by = c;
    desc.meshes.push_back(m);
    return build_scene(desc, std::vector<Volume>{});
}

// One pass of `spp` samples of sample 0's wavelengths, the fourth lane evaluated at lane
// `copy`'s wavelength; film R, G, B = lanes 0, 3, 1 (the albedo feature likewise).
Film render_lanes(const RenderScene& scene, int copy, int spp) {
    const SpectralPalette spectra(scene);
    const HeroWavelengths w = hero_path_wavelengths(scene.desc.film.spectral, 0, scene.desc.film.seed);
    const std::array<SpectralChannel, 3> first = w.first_three();
    const ScenePalette palette = spectra.at(first);
    glm::mat4x3 route(0.f);
    route[0][0] = 1.f, route[3][1] = 1.f, route[1][2] = 1.f;
    const SpectralChannel& c = first[size_t(copy)];
    const HeroLanes lanes{spectra.at({c, c, c}), route, Vec4f(1.f)};
    const int width = scene.desc.film.width, height = scene.desc.film.height;
    const Camera camera(scene.camera, width, height);
    const std::unique_ptr<Integrator> path = make_path_integrator(scene, camera, palette, &lanes);
    AovSet aovs;
    aovs.albedo = true;
    Film film(width, height, aovs);
    RenderOptions o;
    o.quiet = true;
    Progress progress("lanes", 1, "tiles", true);
    render_pass(scene, palette, film, o, SampleRange{0, spp}, progress, nullptr, path.get());
    return film;
}

// Lane 3 (G) equals lane `copy` (R or B) in every pixel, colour and albedo; lanes 0 and 1
// differ somewhere (else the comparison could not tell them apart).
void expect_fourth_follows(const RenderScene& scene, const char* what) {
    for (int copy : {0, 1}) {
        const Film f = render_lanes(scene, copy, 4);
        const int channel = copy == 0 ? 0 : 2;
        int differing = 0;
        double level = 0.0;
        for (size_t i = 0; i < f.rgba.size(); ++i) {
            ASSERT_EQ(f.rgba[i].g, f.rgba[i][channel]) << what << ", fourth lane at lane " << copy << "'s wavelength, pixel " << i;
            ASSERT_EQ(f.albedo[i].g, f.albedo[i][channel]) << what << ", albedo, pixel " << i;
            differing += std::abs(f.rgba[i].r - f.rgba[i].b) > 1e-3f * std::max(f.rgba[i].r, 1e-3f);
            level += f.rgba[i].r;
        }
        std::printf("%s, fourth lane at lane %d's wavelength: equal in all %zu pixels; lanes 0 and 1 differ in %d (mean lane 0 %.4f)\n",
                    what, copy, f.rgba.size(), differing, level / double(f.rgba.size()));
        EXPECT_GT(differing, int(f.rgba.size() / 4)) << what;
    }
}

}  // namespace

TEST(HeroLanes, FourthLaneFollowsItsWavelengthOnSurfaces) { expect_fourth_follows(surfaces_scene(), "surfaces"); }

TEST(HeroLanes, FourthLaneFollowsItsWavelengthInTheMedium) {
    const test_path::PathRig rig(load_scene_file(source("tests/data/path/heterogeneous.toml"),
                                                 {"film.colour=\"spectral\"", "film.width=24", "film.height=24"}));
    expect_fourth_follows(rig.scene, "scattering medium");
}

TEST(HeroLanes, FourthLaneFollowsItsWavelengthThroughAColouredAbsorber) {
    const SceneDesc desc = parse_scene(
        test_slab::slab_scene("spectral", "", "[volume.medium]\nabsorption_length = 1.0\n[render]\nmode = \"path\"\n"), "slab.toml");
    std::vector<Volume> v;
    v.push_back(test_slab::two_layers());
    expect_fourth_follows(build_scene(desc, std::move(v)), "coloured absorber");
}
