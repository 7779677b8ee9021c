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

using namespace voxray;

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

// Two filters in a backlit slab: 20 slices of value 1 (filter 1) then 20 of value 2 (filter
// 2), nearest reconstruction, seen along +z by an orthographic camera. The grid box spans
// voxel centres 0..39, so each layer is 19.5 voxels = 1.95 mm thick.
const char* kSlab = R"(
[film]
width = 4
height = 4
background = 1
colour = "MODE"
SPECTRAL
[camera]
projection = "orthographic"
position = [0.35, 0.35, -10]
look_at = [0.35, 0.35, 10]
up = [0, 1, 0]
view_height = 0.3
[render]
mode = "absorption"
absorption_length = 1.0
[[volume]]
phantom = { kind = "sphere", dims = 8 }
reconstruction = "nearest"
step = 0.01
[volume.opacity]
points = [{ value = 0.5, alpha = 1 }, { value = 2.5, alpha = 1 }]
[volume.material]
points = [{ value = 0.5, color = FILTER1 }, { value = 1.5, color = FILTER1 }, { value = 1.51, color = FILTER2 }, { value = 2.5, color = FILTER2 }]
)";

// Smooth band-pass filters (transmittance of 1 mm), tabulated every 10 nm: a yellow one and a
// cyan one whose pass bands overlap in the green.
double filter1(double nm) { return 0.08 + 0.9 / (1.0 + std::exp(-(nm - 520.0) / 12.0)); }
double filter2(double nm) { return 0.1 + 0.85 * std::exp(-std::pow((nm - 500.0) / 45.0, 2.0)); }

std::string table_of(double (*f)(double)) {
    std::string s = "{ spectrum = [";
    for (int nm = 360; nm <= 830; nm += 10) s += "[" + std::to_string(nm) + ", " + std::to_string(f(nm)) + "], ";
    return s + "] }";
}

Volume two_layers() {
    GridGeometry g;
    g.dims = Vec3i(8, 8, 40);
    g.spacing = Vec3d(0.1);
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v.set_value(i, j, k, k < 20 ? 1.0 : 2.0);
    v.update_range();
    return v;
}

// The closed form as the renderer defines its colour: white backlight = unit-luminance D65,
// XYZ relative to D65, white-balanced onto D65's matrix white, then Rec.709.
Vec3d closed_form_rgb(double d1, double d2) {
    const Spectrum backlight = normalised_to_unit_luminance(cie_illuminant(CieIlluminant::D65));
    auto table = [](double (*f)(double)) {
        std::vector<std::pair<double, double>> t;
        for (int nm = 360; nm <= 830; nm += 10) t.push_back({double(nm), f(nm)});
        return Spectrum::from_table(t);
    };
    const Spectrum tau1 = table(filter1), tau2 = table(filter2);
    std::vector<std::pair<double, double>> out;
    for (int nm = Spectrum::kFirstNm; nm <= Spectrum::kLastNm; ++nm)
        out.push_back({double(nm), backlight(nm) * std::pow(tau1(nm), d1) * std::pow(tau2(nm), d2)});
    const Vec3d white = emission_to_xyz(backlight);
    const Vec3d d65 = rgb_to_xyz(ColourSpace::linear_rec709) * Vec3d(1.0);
    return xyz_to_rgb(ColourSpace::linear_rec709) * (emission_to_xyz(Spectrum::from_table(out)) * d65 / white);
}

double max_component(const Vec3d& v) { return std::max(v.x, std::max(v.y, v.z)); }

Vec3f centre_pixel(const Film& f) { return Vec3f(f.rgba[f.pixel_index(2, 2)]); }

TEST(SpectralRender, BeerLambertThroughTwoFiltersMatchesTheClosedForm) {
    const Vec3d want = closed_form_rgb(1.95, 1.95);
    auto render_mode = [&](const std::string& mode, const std::string& spectral) {
        return centre_pixel(render_text(with(kSlab, {{"MODE", mode}, {"SPECTRAL", spectral}, {"FILTER1", table_of(filter1)},
                                                     {"FILTER1", table_of(filter1)}, {"FILTER2", table_of(filter2)},
                                                     {"FILTER2", table_of(filter2)}}),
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
    std::string text = with(kSlab, {{"MODE", "spectral"}, {"SPECTRAL", "spp = 64\nspectral = { sampling = \"hero\", wavelengths = 6 }"},
                                    {"FILTER1", table_of(filter1)}, {"FILTER1", table_of(filter1)},
                                    {"FILTER2", table_of(filter2)}, {"FILTER2", table_of(filter2)}});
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
