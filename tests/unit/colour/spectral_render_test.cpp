// film.colour = "spectral" (issue 6) end to end:
//  - a grey world (grey materials, white lights, grey background) renders as in rgb: greys are
//    exact constant spectra and white light is D65, so every wavelength carries the same image;
//  - coloured absorption through two filter layers (Beer-Lambert per wavelength) against the
//    closed form T(l) = tau1(l)^(d1/L) * tau2(l)^(d2/L), integrated at 1 nm against the CIE
//    observer: bins and hero sampling converge to it, rgb does not (the RGB of a filter's power
//    is not the power of its RGB);
//  - every integrator renders in every colour mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/spectrum.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"
#include "filter_slab.h"

using namespace voxray;
using namespace voxray::test_slab;

namespace {

std::string with(std::string text, const std::vector<std::pair<std::string, std::string>>& subs) {
    for (const auto& [key, value] : subs) {
        const size_t at = text.find(key);
        if (at == std::string::npos) throw std::runtime_error("no " + key);
        text.replace(at, key.size(), value);
    }
    return text;
}

Film render_text(const std::string& text, std::vector<Volume> volumes = {}) {
    const SceneDesc desc = parse_scene(text, "spectral.toml");
    RenderScene scene = volumes.empty() ? build_scene(desc) : build_scene(desc, std::move(volumes));
    Film film(desc.film.width, desc.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film;
}

struct Difference {
    float max_abs = 0.f, mean_abs = 0.f, brightest = 0.f;
};

Difference difference(const Film& a, const Film& b) {
    Difference d;
    double sum = 0.0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float e = std::abs(a.rgba[i][c] - b.rgba[i][c]);
            d.max_abs = std::max(d.max_abs, e);
            d.brightest = std::max(d.brightest, a.rgba[i][c]);
            sum += e;
        }
    d.mean_abs = float(sum / double(3 * a.rgba.size()));
    return d;
}

const char* kGreyWorld = R"(
[film]
width = 40
height = 30
background = 0.2
colour = "MODE"
[camera]
position = [60, -70, 50]
look_at = [0, 0, 0]
[[volume]]
phantom = { kind = "sphere", dims = 32, blur = 1.5 }
[volume.opacity]
points = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.05 }, { value = 255, alpha = 0.6 }]
[volume.material]
points = [{ value = 0, color = 0.3 }, { value = 255, color = 0.9, specular = 0.5 }]
[[csg]]
name = "box"
material = { color = 0.6, opacity = 0.5, specular = 0.3 }
tree = { primitive = "box", min = [-5, -25, -5], max = [25, 5, 8] }
[[light]]
type = "directional"
direction = [0.3, 0.6, -0.7]
intensity = 0.8
[[light]]
type = "ambient"
intensity = 0.3
)";

TEST(SpectralRender, GreyWorldEqualsRgb) {
    const Film rgb = render_text(with(kGreyWorld, {{"MODE", "rgb"}}));
    for (const char* sampling : {"bins", "hero"}) {
        const Film spectral = render_text(with(kGreyWorld, {{"MODE", std::string("spectral\"\nspectral = { sampling = \"") + sampling + "\", wavelengths = 9 }\n#\""}}));
        const Difference d = difference(rgb, spectral);
        std::printf("grey world, spectral (%s) vs rgb: max |diff| %.2e, brightest %.3f\n", sampling, d.max_abs, d.brightest);
        EXPECT_GT(d.brightest, 0.3f);
        EXPECT_LT(d.max_abs, 2e-4f) << sampling;
    }
}

const char* kAbsorption = "[render]\nmode = \"absorption\"\nabsorption_length = 1.0\n";

double max_component(const Vec3d& v) { return std::max(v.x, std::max(v.y, v.z)); }

Vec3f centre_pixel(const Film& f) { return Vec3f(f.rgba[f.pixel_index(2, 2)]); }

TEST(SpectralRender, BeerLambertThroughTwoFiltersMatchesTheClosedForm) {
    const Vec3d want = closed_form_rgb(1.95, 1.95);
    auto render_mode = [&](const std::string& mode, const std::string& spectral) {
        return centre_pixel(render_text(slab_scene(mode, spectral, kAbsorption),
                                        [] { std::vector<Volume> v; v.push_back(two_layers()); return v; }()));
    };
    auto error = [&](const Vec3f& got) { return float(max_component(glm::abs(Vec3d(got) - want))); };
    const Vec3f bins81 = render_mode("spectral", "spectral = { sampling = \"bins\", wavelengths = 81 }");
    const Vec3f bins18 = render_mode("spectral", "spectral = { sampling = \"bins\", wavelengths = 18 }");
    const Vec3f rgb = render_mode("rgb", "");
    std::printf("slab through two filters, closed form (%.5f, %.5f, %.5f)\n", want.r, want.g, want.b);
    std::printf("  spectral 81 bins (%.5f, %.5f, %.5f) max |err| %.2e\n", bins81.r, bins81.g, bins81.b, error(bins81));
    std::printf("  spectral 18 bins (%.5f, %.5f, %.5f) max |err| %.2e\n", bins18.r, bins18.g, bins18.b, error(bins18));
    std::printf("  rgb              (%.5f, %.5f, %.5f) max |err| %.2e\n", rgb.r, rgb.g, rgb.b, error(rgb));
    EXPECT_LT(error(bins81), 2e-3f);
    EXPECT_LT(error(bins18), 1e-2f);
    EXPECT_GT(error(rgb), 5.f * error(bins81)) << "rgb should not reproduce spectral filtering";
}

// The film.spp samples of the hero mode each carry their own wavelengths; with enough of them
// the result converges to the closed form too.
TEST(SpectralRender, HeroWavelengthsConvergeOnTheSlab) {
    const Vec3d want = closed_form_rgb(1.95, 1.95);
    std::string text = slab_scene("spectral", "spp = 64\nspectral = { sampling = \"hero\", wavelengths = 6 }", kAbsorption);
    std::vector<Volume> v;
    v.push_back(two_layers());
    const Vec3f got = centre_pixel(render_text(text, std::move(v)));
    const float err = float(max_component(glm::abs(Vec3d(got) - want)));
    std::printf("slab, hero 6 wavelengths x 64 spp: (%.5f, %.5f, %.5f) max |err| %.2e\n", got.r, got.g, got.b, err);
    EXPECT_LT(err, 5e-3f);
}

// Every integrator in every colour mode: finite pixels, an image that is not blank, and close
// to the rgb image (all modes show the same scene; how close depends on the mode).
const char* kModes = R"(
[film]
width = 24
height = 18
background = 0.1
colour = "MODE"
[render]
mode = "RAY"
colour = "PROJ"
[camera]
position = [60, -70, 50]
look_at = [0, 0, 0]
[[volume]]
phantom = { kind = "sphere", dims = 24, blur = 1.5 }
[volume.opacity]
points = [{ value = 0, alpha = 0 }, { value = 60, alpha = 0.05 }, { value = 255, alpha = 0.6 }]
[volume.material]
points = [{ value = 0, color = [0.9, 0.5, 0.3] }, { value = 255, color = [0.5, 0.6, 0.9] }]
SURFACE
)";

// Spread of the green channel over the image (0 for a blank one).
float spread(const Film& f) {
    float lo = 1e9f, hi = -1e9f;
    for (const Vec4f& p : f.rgba) {
        lo = std::min(lo, p.g);
        hi = std::max(hi, p.g);
    }
    return hi - lo;
}

TEST(SpectralRender, EveryIntegratorRendersInEveryColourMode) {
    struct Case { const char* ray; const char* proj; const char* surface; };
    const Case cases[] = {
        {"dvr", "window", ""}, {"mip", "window", ""}, {"mip", "classified", ""}, {"minip", "window", ""},
        {"sum", "classified", ""}, {"average", "window", ""}, {"isosurface", "window", ""}, {"absorption", "window", ""},
        {"adaptive_dvr", "window", ""}, {"adaptive_additive", "window", ""},
        {"two_level", "window", "[[volume.object]]\nname = \"shell\"\nrange = [0, 120]\nmode = \"mip\"\ncolor = [0.3, 0.5, 0.9]\nopacity = 0.5\n"
                                "[[volume.object]]\nname = \"core\"\nrange = [120, 256]\nmode = \"dvr\""},
        {"dvr", "window", "[[csg]]\nname = \"b\"\nmaterial = { color = [0.2, 0.8, 0.3], opacity = 0.6 }\ntree = { primitive = \"box\", min = [-5, -5, -5], max = [5, 5, 20] }"},
    };
    for (const Case& c : cases) {
        const std::string base = with(kModes, {{"RAY", c.ray}, {"PROJ", c.proj}, {"SURFACE", c.surface}});
        const Film rgb = render_text(with(base, {{"MODE", "rgb"}}));
        for (const char* mode : {"xyz", "luv", "spectral"}) {
            const Film f = render_text(with(base, {{"MODE", mode}}));
            const Difference d = difference(rgb, f);
            bool finite = true;
            for (const Vec4f& p : f.rgba)
                finite = finite && std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a);
            std::printf("%-10s %-10s %-4s %-8s vs rgb: mean |diff| %.4f, max %.4f\n", c.ray, c.proj, std::string(c.surface).find("[[csg]]") != std::string::npos ? "+csg" : "",
                        mode, d.mean_abs, d.max_abs);
            EXPECT_TRUE(finite) << c.ray << " " << mode;
            // minip of this phantom is the empty outside everywhere: blank in every mode.
            if (std::string(c.ray) != "minip") EXPECT_GT(spread(f), 0.02f) << c.ray << " " << mode << ": blank image";
            EXPECT_NEAR(spread(f), spread(rgb), 0.05f * spread(rgb) + 1e-3f) << c.ray << " " << mode;
            EXPECT_LT(d.mean_abs, 0.02f) << c.ray << " " << c.proj << " " << mode;
        }
    }
}

}  // namespace
