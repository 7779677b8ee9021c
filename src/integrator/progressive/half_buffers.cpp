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

void HalfBuffers::add_pass(const Film& pass, int spp, int half, const std::vector<uint8_t>* active) {
    std::vector<glm::dvec4>& sum = m_sum[half & 1];
    std::vector<int>& count = m_n[half & 1];
    for (size_t i = 0; i < sum.size(); ++i) {
        if (active && !(*active)[i]) continue;
        sum[i] += glm::dvec4(pass.rgba[i]) * double(spp);
        count[i] += spp;
    }
}

void HalfBuffers::resolve(Film& film) const {
    for (size_t i = 0; i < film.rgba.size(); ++i)
        if (const int n = samples(i)) {
            film.rgba[i] = Vec4f((m_sum[0][i] + m_sum[1][i]) / double(n));
            film.done[i] = 1;
        }
}

glm::dvec3 HalfBuffers::pixel_mean(size_t i) const {
    const int n = samples(i);
    return n ? (glm::dvec3(m_sum[0][i]) + glm::dvec3(m_sum[1][i])) / double(n) : glm::dvec3(0.0);
}

double HalfBuffers::pixel_variance(size_t i) const {
    const double na = m_n[0][i], nb = m_n[1][i];
    if (na == 0 || nb == 0) return std::numeric_limits<double>::quiet_NaN();
    const glm::dvec3 d = glm::dvec3(m_sum[0][i]) / na - glm::dvec3(m_sum[1][i]) / nb;
    return (d.x * d.x + d.y * d.y + d.z * d.z) / 3.0 * na * nb / ((na + nb) * (na + nb));
}

double HalfBuffers::image_mean() const {
    double value = 0.0;
    for (size_t i = 0; i < pixels(); ++i) {
        const glm::dvec3 m = pixel_mean(i);
        value += (m.x + m.y + m.z) / 3.0;
    }
    return value / double(std::max<size_t>(1, pixels()));
}

double HalfBuffers::relative_error() const {
    double variance = 0.0;
    for (size_t i = 0; i < pixels(); ++i) variance += pixel_variance(i);  // NaN while a half is empty
    if (std::isnan(variance)) return variance;
    const double value = image_mean();
    if (value <= 0.0) return variance > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    return std::sqrt(variance / double(pixels())) / value;
}

}  // namespace voxray
