// A path-traced scene for the tests: built from TOML text, traced sample by sample exactly as
// the frame loop traces it (render_pixel_sample), with per-pixel means and standard errors so
// every assertion can be stated as k standard errors of an estimator.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

namespace voxray::test_path {

// The mean of n independent samples of one pixel channel and its standard error.
struct Estimate {
    double mean = 0.0;
    double stderr_ = 0.0;
    double variance = 0.0;  // of one sample
};

struct PathRig {
    RenderScene scene;
    std::unique_ptr<Camera> camera;
    std::unique_ptr<Integrator> integrator;

    explicit PathRig(const std::string& toml, const std::vector<std::string>& overrides = {})
        : PathRig(parse_scene(toml, "<test>", overrides)) {}
    explicit PathRig(const SceneDesc& desc) : scene(build_scene(desc)) {
        camera = std::make_unique<Camera>(scene.camera, scene.desc.film.width, scene.desc.film.height);
        integrator = make_integrator(scene, *camera);
    }

    PixelSample sample(int x, int y, int s) const {
        SampleCounters c;
        return render_pixel_sample(scene, *camera, *integrator, x, y, s, c);
    }

    // channel 0-2: RGB, 3: alpha; samples [first, first + n).
    Estimate pixel(int x, int y, int n, int channel = 0, int first = 0) const {
        double sum = 0.0, sum2 = 0.0;
        for (int s = first; s < first + n; ++s) {
            const double v = sample(x, y, s).rgba[channel];
            sum += v;
            sum2 += v * v;
        }
        Estimate e;
        e.mean = sum / n;
        e.variance = std::max(0.0, sum2 / n - e.mean * e.mean) * n / std::max(1, n - 1);
        e.stderr_ = std::sqrt(e.variance / n);
        return e;
    }

    // All four channels at once: samples [first, first + n).
    std::array<Estimate, 4> pixel_rgba(int x, int y, int n, int first = 0) const {
        double sum[4] = {0, 0, 0, 0}, sum2[4] = {0, 0, 0, 0};
        for (int s = first; s < first + n; ++s) {
            const Vec4f v = sample(x, y, s).rgba;
            for (int c = 0; c < 4; ++c) sum[c] += v[c], sum2[c] += double(v[c]) * v[c];
        }
        std::array<Estimate, 4> e;
        for (int c = 0; c < 4; ++c) {
            e[c].mean = sum[c] / n;
            e[c].variance = std::max(0.0, sum2[c] / n - e[c].mean * e[c].mean) * n / std::max(1, n - 1);
            e[c].stderr_ = std::sqrt(e[c].variance / n);
        }
        return e;
    }

    // The frame loop over the whole film (threads as given; 0 = all cores).
    Film render(int threads = 0) const {
        Film film(scene.desc.film.width, scene.desc.film.height, AovSet{});
        RenderOptions o;
        o.quiet = true;
        o.threads = threads;
        voxray::render(scene, film, o);
        return film;
    }
};

// A film's mean of one channel over all pixels.
inline double image_mean(const Film& f, int channel = 0) {
    double s = 0.0;
    for (const Vec4f& p : f.rgba) s += p[channel];
    return s / double(f.rgba.size());
}

}  // namespace voxray::test_path
