// Shared pieces of the light tests: a running mean with its standard error, the irradiance
// estimator E = mean(L max(0, cos) / pdf) over a light's own samples, quadrature of a light's
// solid-angle density over a cone of directions, in-memory and on-disk test maps, and a scratch
// directory. Every random number comes from voxray::Rng with a fixed seed per test.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "voxray/core/rng.h"
#include "voxray/core/sampling.h"
#include "voxray/shading/lights/path_light.h"

namespace voxray::lights_test {

// Welford's running mean and variance, in double.
struct MeanVar {
    double n = 0, mean = 0, m2 = 0;
    void add(double x) {
        n += 1;
        const double d = x - mean;
        mean += d / n;
        m2 += d * (x - mean);
    }
    double variance() const { return n > 1 ? m2 / (n - 1) : 0.0; }
    double std_error() const { return n > 0 ? std::sqrt(variance() / n) : 0.0; }
};

inline Vec2f next2(Rng& rng) {
    const float a = rng.uniform();
    return Vec2f(a, rng.uniform());
}

// The irradiance at p on a surface of normal n (red channel) from n_samples of the light's own
// sampling: the estimator a path tracer's next-event estimation forms, with its standard error.
inline MeanVar irradiance_by_sampling(const PathLight& light, const Vec3f& p, const Vec3f& n, int n_samples,
                                      uint64_t seed) {
    Rng rng(seed, 1, 0);
    MeanVar mv;
    for (int i = 0; i < n_samples; ++i) {
        const LightSample s = light.sample(p, next2(rng));
        double v = 0.0;
        if (s.pdf > 0.f) v = double(s.radiance.x) * std::max(0.0, double(glm::dot(s.wi, n))) / double(s.pdf);
        mv.add(v);
    }
    return mv;
}

// The integral of light.pdf(p, .) over the directions within theta_max of axis (a cone that
// holds the light's support), by the midpoint rule on an n_c x n_phi grid uniform in
// (1 - cos theta, phi): every cell has the same solid angle, so the sum is a plain average.
inline double pdf_integral_over_cone(const PathLight& light, const Vec3f& p, const Vec3f& axis,
                                     double one_minus_cos_max, int n_c, int n_phi) {
    const Frame frame = Frame::from_normal(axis);
    const double cell = one_minus_cos_max / n_c * (2.0 * kPi / n_phi);
    double sum = 0.0;
    for (int i = 0; i < n_c; ++i) {
        const double omc = (i + 0.5) * one_minus_cos_max / n_c;
        const double z = 1.0 - omc, r = std::sqrt(std::max(0.0, omc * (2.0 - omc)));
        for (int j = 0; j < n_phi; ++j) {
            const double phi = (j + 0.5) * 2.0 * kPi / n_phi;
            const Vec3f w = glm::normalize(frame.to_world(Vec3f(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z))));
            sum += double(light.pdf(p, w));
        }
    }
    return sum * cell;
}

// A scratch directory under the system's temp dir, removed with everything in it.
class ScratchDir {
public:
    ScratchDir() {
        std::random_device rd;
        m_path = std::filesystem::temp_directory_path() / ("voxray-lights-test-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

// Writes width x height RGB floats (row 0 at the top) as an image OIIO picks by extension.
inline void write_float_image(const std::string& path, int width, int height, const std::vector<float>& rgb,
                              int channels = 3, OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error("cannot create a writer for " + path + ": " + OIIO::geterror());
    OIIO::ImageSpec spec(width, height, channels, type);
    if (!out->open(path, spec)) throw std::runtime_error("cannot open " + path + ": " + out->geterror());
    if (!out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()))
        throw std::runtime_error("cannot write " + path + ": " + out->geterror());
    out->close();
}

// A map filled by f(x, y) -> RGB, texel by texel, row 0 at the top.
template <class F> std::vector<Vec3f> make_texels(int width, int height, F&& f) {
    std::vector<Vec3f> t(size_t(width) * size_t(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) t[size_t(y) * size_t(width) + size_t(x)] = f(x, y);
    return t;
}

// A test sky, height x 2 height: a blue-to-white gradient over the upper hemisphere, a small
// bright warm "sun" blob, a black band below the horizon and a dim ground -- varied enough that
// importance sampling matters, with black texels that it must never draw.
inline std::shared_ptr<const EnvironmentMap> test_sky_map(int height) {
    const int width = 2 * height;
    auto texels = make_texels(width, height, [&](int x, int y) {
        const float v = 1.f - (y + 0.5f) / height, u = (x + 0.5f) / width;
        if (v > 0.5f) {
            const float t = (v - 0.5f) * 2.f;
            Vec3f sky = glm::mix(Vec3f(0.9f, 0.9f, 1.f), Vec3f(0.2f, 0.4f, 1.f), t);
            const float du = u - 0.3f, dv = v - 0.7f;
            if (du * du + dv * dv < 0.03f * 0.03f) sky += Vec3f(400.f, 380.f, 300.f);
            return sky;
        }
        if (v > 0.42f) return Vec3f(0.f);
        return Vec3f(0.1f, 0.08f, 0.05f) * (1.f + 0.5f * std::sin(20.f * u));
    });
    return std::make_shared<const EnvironmentMap>(std::move(texels), width, height, "test sky");
}

// Prints a figure the report quotes, in one greppable form.
inline void figure(const char* what, double got, double want, double tol) {
    std::printf("[ figure ] %-58s got %.7g want %.7g |diff| %.3g tol %.3g\n", what, got, want, std::abs(got - want), tol);
}

}  // namespace voxray::lights_test
