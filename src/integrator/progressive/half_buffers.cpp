#include <cmath>
#include <limits>

#include "voxray/integrator/progressive.h"

namespace voxray {

HalfBuffers::HalfBuffers(int width, int height) {
    for (auto& s : m_sum) s.assign(size_t(width) * size_t(height), glm::dvec4(0.0));
}

void HalfBuffers::add_pass(const Film& pass, int spp, int half) {
    std::vector<glm::dvec4>& sum = m_sum[half & 1];
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += glm::dvec4(pass.rgba[i]) * double(spp);
    m_n[half & 1] += spp;
}

void HalfBuffers::resolve(Film& film) const {
    const double inv = 1.0 / double(std::max(1, spp()));
    for (size_t i = 0; i < film.rgba.size(); ++i) film.rgba[i] = Vec4f((m_sum[0][i] + m_sum[1][i]) * inv);
}

double HalfBuffers::pixel_variance(size_t i) const {
    const double na = m_n[0], nb = m_n[1];
    if (na == 0 || nb == 0) return std::numeric_limits<double>::quiet_NaN();
    const glm::dvec3 d = glm::dvec3(m_sum[0][i]) / na - glm::dvec3(m_sum[1][i]) / nb;
    return (d.x * d.x + d.y * d.y + d.z * d.z) / 3.0 * na * nb / ((na + nb) * (na + nb));
}

double HalfBuffers::relative_error() const {
    if (m_n[0] == 0 || m_n[1] == 0) return std::numeric_limits<double>::quiet_NaN();
    double variance = 0.0, value = 0.0;
    const double inv = 1.0 / double(spp());
    for (size_t i = 0; i < m_sum[0].size(); ++i) {
        variance += pixel_variance(i);
        const glm::dvec3 m = (glm::dvec3(m_sum[0][i]) + glm::dvec3(m_sum[1][i])) * inv;
        value += (m.x + m.y + m.z) / 3.0;
    }
    if (value <= 0.0) return variance > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    const double n = double(m_sum[0].size());
    return std::sqrt(variance / n) / (value / n);
}

}  // namespace voxray
