#include <cmath>
#include <limits>

#include "voxray/integrator/progressive.h"

namespace voxray {

HalfBuffers::HalfBuffers(int width, int height) {
    const size_t n = size_t(width) * size_t(height);
    for (int h = 0; h < 2; ++h) {
        m_sum[h].assign(n, glm::dvec4(0.0));
        m_n[h].assign(n, 0);
    }
}

HalfBuffers::Estimate HalfBuffers::add_pass(const Film& pass, int spp, int half, const std::vector<uint8_t>* active) {
    std::vector<glm::dvec4>& sum = m_sum[half & 1];
    std::vector<int>& count = m_n[half & 1];
    const bool albedo = !pass.albedo.empty(), normal = !pass.feature_normal.empty();
    if (albedo && m_albedo.empty()) m_albedo.assign(sum.size(), glm::dvec3(0.0));
    if (normal && m_normal.empty()) m_normal.assign(sum.size(), glm::dvec3(0.0));
    // One sweep adds the pass and sums the image's mean and variance (as image_mean and
    // relative_error do, in the same order): the progressive loop reads them after every pass.
    double value = 0.0, variance = 0.0;
    m_stats.resize(sum.size());
    for (size_t i = 0; i < sum.size(); ++i) {
        if (!active || (*active)[i]) {
            sum[i] += glm::dvec4(pass.rgba[i]) * double(spp);
            count[i] += spp;
            if (albedo) m_albedo[i] += glm::dvec3(pass.albedo[i]) * double(spp);
            if (normal) m_normal[i] += glm::dvec3(pass.feature_normal[i]) * double(spp);
        }
        const glm::dvec3 m = pixel_mean(i);
        m_stats[i] = glm::dvec2((m.x + m.y + m.z) / 3.0, pixel_variance(i));
        value += m_stats[i].x;
        variance += m_stats[i].y;
    }
    Estimate e;
    e.image_mean = value / double(std::max<size_t>(1, pixels()));
    e.relative_error = relative_error_of(variance, e.image_mean);
    return e;
}

void HalfBuffers::resolve(Film& film) const {
    const bool albedo = !film.albedo.empty() && !m_albedo.empty(), normal = !film.feature_normal.empty() && !m_normal.empty();
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const int n = samples(i);
        if (!n) continue;
        film.rgba[i] = Vec4f((m_sum[0][i] + m_sum[1][i]) / double(n));
        film.done[i] = 1;
        if (albedo) film.albedo[i] = Vec3f(m_albedo[i] / double(n));
        if (normal) film.feature_normal[i] = Vec3f(m_normal[i] / double(n));
        if (!film.variance.empty()) film.variance[i] = Vec3f(pixel_variance_rgb(i));
    }
}

glm::dvec3 HalfBuffers::pixel_mean(size_t i) const {
    const int n = samples(i);
    return n ? (glm::dvec3(m_sum[0][i]) + glm::dvec3(m_sum[1][i])) / double(n) : glm::dvec3(0.0);
}

glm::dvec3 HalfBuffers::pixel_variance_rgb(size_t i) const {
    const double na = m_n[0][i], nb = m_n[1][i];
    if (na == 0 || nb == 0) return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    const glm::dvec3 d = glm::dvec3(m_sum[0][i]) / na - glm::dvec3(m_sum[1][i]) / nb;
    return d * d * (na * nb / ((na + nb) * (na + nb)));
}

double HalfBuffers::pixel_variance(size_t i) const {
    const glm::dvec3 v = pixel_variance_rgb(i);
    return (v.x + v.y + v.z) / 3.0;
}

double HalfBuffers::image_mean() const {
    double value = 0.0;
    for (size_t i = 0; i < pixels(); ++i) {
        const glm::dvec3 m = pixel_mean(i);
        value += (m.x + m.y + m.z) / 3.0;
    }
    return value / double(std::max<size_t>(1, pixels()));
}

double HalfBuffers::relative_error(double value) const {
    double variance = 0.0;
    for (size_t i = 0; i < pixels(); ++i) variance += pixel_variance(i);  // NaN while a half is empty
    return relative_error_of(variance, value);
}

double HalfBuffers::relative_error_of(double variance, double value) const {
    if (std::isnan(variance)) return variance;
    if (value <= 0.0) return variance > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    return std::sqrt(variance / double(pixels())) / value;
}

}  // namespace voxray
