// Accuracy and cost of every reconstruction filter and gradient estimator, against analytic
// fields (DESIGN "Accuracy is measured, not assumed"). Writes a markdown report:
//
//   accuracy [--out docs/accuracy.md] [--samples N]
//
// For each field: N random points (fixed seed) at least 3 voxels from the faces, so every
// filter's taps lie inside the grid. Value: RMSE and max |error| against the analytic value.
// Gradient: mean and max angle between the estimate and the analytic gradient, at points where
// |analytic gradient| is at least 10% of its maximum over the points (elsewhere the direction is
// noise). Time: ns per call, single thread, and as a ratio to trilinear value() / central
// gradient(), the renderer's defaults -- ratios from one run are what compare across machines.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "voxray/film/film.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"
#include "voxray/volume/phantom/analytic_fields.h"
#include "voxray/volume/phantom/phantom.h"
#include "voxray/volume/sampler.h"
#include "voxray/volume/sampling.h"

using namespace voxray;

namespace {

struct Field {
    std::string name, params;
    PhantomSpec spec;
};

struct Variant {
    std::string label;
    SamplingDesc desc;
};

struct Points {
    std::vector<Vec3f> index;      // continuous index coordinates
    std::vector<double> value;     // analytic value
    std::vector<Vec3d> gradient;   // analytic gradient, index units
    double max_gradient = 0.0;
};

Points make_points(const Field& f, int n) {
    const GridGeometry geo = phantom_geometry(f.spec);
    const auto truth = phantom_field(f.spec);
    std::mt19937 rng(20261213);
    Points pts;
    const double margin = 3.0;
    std::uniform_real_distribution<double> ux(margin, f.spec.dims.x - 1 - margin), uy(margin, f.spec.dims.y - 1 - margin),
        uz(margin, f.spec.dims.z - 1 - margin);
    for (int i = 0; i < n; ++i) {
        const Vec3d ijk(ux(rng), uy(rng), uz(rng));
        const FieldSample s = truth(geo.world_from_index(ijk));
        pts.index.push_back(Vec3f(ijk));
        pts.value.push_back(s.value);
        // d/d(index) = spacing * d/d(world) for the phantoms' identity directions.
        pts.gradient.push_back(s.gradient * f.spec.spacing);
        pts.max_gradient = std::max(pts.max_gradient, glm::length(pts.gradient.back()));
    }
    return pts;
}

template <class F>
double ns_per_call(const std::vector<Vec3f>& p, F&& call) {
    double best = 1e300;
    for (int rep = 0; rep < 15; ++rep) {  // best of 15: the least disturbed by other processes
        const auto t0 = std::chrono::steady_clock::now();
        float sink = 0.f;
        for (const Vec3f& q : p) sink += call(q);
        const auto t1 = std::chrono::steady_clock::now();
        volatile float keep = sink;
        (void)keep;
        best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / double(p.size()));
    }
    return best;
}

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

void report_field(std::ostream& md, const Field& f, int n) {
    const Volume volume = make_phantom(f.spec);
    const Points pts = make_points(f, n);
    md << "\n## " << f.name << "\n\n" << f.params << "\n\n";

    auto d = [](Reconstruction r, GradientEstimator g, bool prefilter = false, bool cache = false) {
        SamplingDesc s;
        s.reconstruction = r;
        s.gradient = g;
        s.prefilter = prefilter;
        s.gradient_cache = cache;
        return s;
    };
    using R = Reconstruction;
    using G = GradientEstimator;
    const std::vector<Variant> filters{{"nearest", d(R::nearest, G::central)},
                                       {"trilinear", d(R::trilinear, G::central)},
                                       {"tricubic-bspline (approximating)", d(R::tricubic_bspline, G::central)},
                                       {"tricubic-bspline, prefilter (interpolating)", d(R::tricubic_bspline, G::central, true)},
                                       {"catmull-rom", d(R::catmull_rom, G::central)}};
    // Voxel estimators blend trilinearly whatever the reconstruction; "filter" differs per filter.
    const std::vector<Variant> estimators{
        {"central", d(R::trilinear, G::central)},
        {"central, cache", d(R::trilinear, G::central, false, true)},
        {"intermediate", d(R::trilinear, G::intermediate)},
        {"sobel", d(R::trilinear, G::sobel)},
        {"sobel, cache", d(R::trilinear, G::sobel, false, true)},
        {"filter: trilinear", d(R::trilinear, G::filter_derivative)},
        {"filter: tricubic-bspline", d(R::tricubic_bspline, G::filter_derivative)},
        {"filter: tricubic-bspline, prefilter", d(R::tricubic_bspline, G::filter_derivative, true)},
        {"filter: catmull-rom", d(R::catmull_rom, G::filter_derivative)}};

    // The baselines first, so every row can be given as a ratio.
    const Sampler<float> baseline(volume);
    const double base_value = ns_per_call(pts.index, [&](const Vec3f& p) { return baseline.value(p); });
    const double base_gradient = ns_per_call(pts.index, [&](const Vec3f& p) { return baseline.gradient(p).x; });
    md << "| reconstruction | value RMSE | max abs error | ns / value() | × trilinear |\n|---|---|---|---|---|\n";
    for (const Variant& v : filters) {
        const auto data = prepare_sampling(volume, v.desc);
        const Sampler<float> s(volume, v.desc, data.get());
        double se = 0.0, worst = 0.0;
        for (size_t i = 0; i < pts.index.size(); ++i) {
            const double e = double(s.value(pts.index[i])) - pts.value[i];
            se += e * e;
            worst = std::max(worst, std::abs(e));
        }
        const double ns = ns_per_call(pts.index, [&](const Vec3f& p) { return s.value(p); });
        md << "| " << v.label << " | " << fmt("%.3e", std::sqrt(se / double(pts.index.size()))) << " | "
           << fmt("%.3e", worst) << " | " << fmt("%.1f", ns) << " | " << fmt("%.2f", ns / base_value) << " |\n";
    }
    md << "\n| gradient estimator | mean angle (°) | max angle (°) | ns / gradient() | × central |\n|---|---|---|---|---|\n";
    for (const Variant& v : estimators) {
        const auto data = prepare_sampling(volume, v.desc);
        const Sampler<float> s(volume, v.desc, data.get());
        double sum = 0.0, worst = 0.0;
        int counted = 0;
        for (size_t i = 0; i < pts.index.size(); ++i) {
            if (glm::length(pts.gradient[i]) < 0.1 * pts.max_gradient) continue;
            const Vec3d g(s.gradient(pts.index[i]));
            const double len = glm::length(g);
            const double c = len > 0.0 ? glm::dot(g / len, glm::normalize(pts.gradient[i])) : -1.0;
            const double angle = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
            sum += angle;
            worst = std::max(worst, angle);
            ++counted;
        }
        const double ns = ns_per_call(pts.index, [&](const Vec3f& p) { return s.gradient(p).x; });
        md << "| " << v.label << " | " << fmt("%.3f", sum / std::max(counted, 1)) << " | " << fmt("%.2f", worst) << " | "
           << fmt("%.1f", ns) << " | " << fmt("%.2f", ns / base_gradient) << " |\n";
    }
    md << "\n(" << n << " points; gradient angles over the " << "points with |grad| ≥ 10% of the maximum.)\n";
}

// Isosurface position (issue 3): the first-hit isosurface mode on the voxelized sphere, its
// depth AOV against the exact ray-sphere distance, per reconstruction filter and refinement.
void report_isosurface(std::ostringstream& md) {
    PhantomSpec spec;
    spec.kind = PhantomKind::sphere;
    spec.dims = Vec3i(64);
    spec.type = VoxelType::f32;
    spec.blur_mm = 1.0;
    spec.material = 1.0;
    const double r = resolve_phantom_defaults(spec).radius_mm;
    const Volume volume = make_phantom(spec);
    const int size = 128;
    const double view = 2.0 * r * 1.1, z_eye = 100.0;
    md << "\n## Isosurface position\n\n"
       << "First-hit isosurface (`[render] mode = \"isosurface\"`, iso = 0.5) on the sphere above, orthographic "
       << size << "² view down −z, step 0.5 voxel: |depth − exact ray–sphere distance| in voxels over the pixels "
       << "whose ray hits the sphere at less than 80° incidence.\n\n"
       << "Rays that find no crossing although they hit the true sphere are counted as misses, not averaged in.\n\n"
       << "| reconstruction | refinement | mean error (voxels) | max error (voxels) | misses |\n|---|---|---|---|---|\n";
    for (Reconstruction recon : {Reconstruction::nearest, Reconstruction::trilinear, Reconstruction::tricubic_bspline,
                                 Reconstruction::catmull_rom}) {
        for (const auto& [refine_name, refine] :
             {std::pair{"none", Refinement::none}, {"bisection", Refinement::bisection}, {"secant", Refinement::secant}}) {
            SceneDesc d;
            d.path = "<accuracy>";
            d.film.width = d.film.height = size;
            d.film.transparent = true;
            d.camera.projection = Projection::orthographic;
            d.camera.position = Vec3d(0, 0, z_eye);
            d.camera.look_at = Vec3d(0.0);
            d.camera.up = Vec3d(0, 1, 0);
            d.camera.view_height = view;
            d.camera_auto = false;
            d.render.mode = RayMode::isosurface;
            d.render.iso = 0.5f;
            d.render.iso_set = true;
            d.render.refinement = refine;
            VolumeDesc vd;
            vd.step = 0.5f;
            vd.sampling.reconstruction = recon;
            d.volumes.push_back(vd);
            std::vector<Volume> vols{volume};
            const RenderScene scene = build_scene(d, std::move(vols));
            Film film(size, size, AovSet{true, false, false});
            RenderOptions o;
            o.quiet = true;
            render(scene, film, o);
            double sum = 0.0, worst = 0.0;
            int n = 0, misses = 0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const double u = (x + 0.5 - size / 2.0) * view / size, v = (size / 2.0 - y - 0.5) * view / size;
                    const double rho2 = (u * u + v * v) / (r * r);
                    if (rho2 > std::pow(std::sin(80.0 * kPi / 180.0), 2)) continue;
                    const double exact = z_eye - r * std::sqrt(1.0 - rho2);
                    const double depth = film.depth[film.pixel_index(x, y)];
                    if (!std::isfinite(depth)) {
                        ++misses;
                        continue;
                    }
                    const double e = std::abs(depth - exact);
                    sum += e;
                    worst = std::max(worst, e);
                    ++n;
                }
            char row[200];
            std::snprintf(row, sizeof row, "| %s | %s | %.4f | %.4f | %d of %d |\n", name_of(recon), refine_name,
                          n ? sum / n : 0.0, worst, misses, n + misses);
            md << row;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = "docs/accuracy.md";
    int n = 20000;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) n = std::max(1, std::atoi(argv[++i]));
        else {
            std::cerr << "usage: accuracy [--out docs/accuracy.md] [--samples N]\n";
            return 2;
        }
    }

    std::vector<Field> fields;
    {
        Field f;
        f.name = "Sphere";
        f.spec.kind = PhantomKind::sphere;
        f.spec.dims = Vec3i(64);
        f.spec.type = VoxelType::f32;
        f.spec.blur_mm = 1.0;
        f.spec.material = 1.0;
        f.params = "64³ f32 voxels, spacing 1 mm, radius 0.7 × 31.5 mm = 22.05 mm, partial-volume edge "
                   "Φ(−d/σ) with σ = 1 mm, values 0 (outside) to 1 (inside), no noise.";
        fields.push_back(f);
    }
    {
        Field f;
        f.name = "Marschner–Lobb";
        f.spec.kind = PhantomKind::marschner_lobb;
        f.spec.dims = Vec3i(41);
        f.spec.type = VoxelType::f32;
        f.spec.material = 1.0;
        f.params = "41³ f32 voxels on [−1, 1]³ (the paper's grid), f_M = 6, α = 0.25, values in [0, 1], no noise. "
                   "Near the Nyquist limit: this is where the filters differ most.";
        fields.push_back(f);
    }

    std::ostringstream md;
    md << "# Reconstruction and gradient accuracy\n\n"
       << "Generated by `bench/accuracy.cpp`:\n\n    build/bench/accuracy --out docs/accuracy.md --samples " << n
       << "\n\nRandom points (fixed seed) at least 3 voxels inside the grid; errors against the analytic field "
          "(volume/phantom/analytic_fields.h). Angles are between the estimated gradient and the analytic one. "
          "Timings are single-threaded ns per call on f32 voxels, best of 15 passes, and ratios to trilinear "
          "value() and central gradient() of the same run (the ratios are what carry across machines). "
          "Voxel estimators (central, intermediate, sobel) are blended trilinearly whatever the reconstruction; "
          "\"filter\" is the analytic derivative of the named reconstruction filter (nearest has none).\n";
    for (const Field& f : fields) report_field(md, f, n);
    report_isosurface(md);
    md << "\n## Reading the tables\n\n"
          "- Intermediate differences f(x+1) − f(x) estimate the derivative half a voxel ahead of the voxel they "
          "are stored at, so blending them trilinearly shifts the gradient field by half a voxel: the largest "
          "angular error of the voxel estimators on smooth fields, as the seed's figure 3 shows (sharper, rougher).\n"
          "- Sobel (seed 003 §4.1.3, the misprinted [−3 0 3] row read as [−2 0 2]) smooths across the axis: best "
          "on the sphere, worst of the central-type estimators on Marschner–Lobb, whose detail is near Nyquist.\n"
          "- The approximating B-spline blurs (a one-voxel spike keeps (4/6)³ ≈ 0.30 of its height), which is "
          "why its value error exceeds trilinear's; prefiltered, it is the most accurate filter here.\n"
          "- With gradient_cache the estimator's cost is paid once per voxel (prepare_sampling); per sample only "
          "the blend of 8 cached gradients remains, whatever the estimator.\n";

    std::ofstream file(out);
    if (!file) {
        std::cerr << "accuracy: cannot write " << out << "\n";
        return 1;
    }
    file << md.str();
    std::cout << md.str();
    return 0;
}
