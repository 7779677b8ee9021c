// LightSampler: a Distribution1D over the lights' powers (light_sampler.h).
#include "voxray/shading/lights/light_sampler.h"

#include <cmath>

namespace voxray {

namespace {

std::vector<float> powers_of(const std::vector<PathLight>& lights, float scene_radius_mm) {
    std::vector<float> p;
    p.reserve(lights.size());
    for (const PathLight& l : lights) {
        const float w = l.power(scene_radius_mm);
        p.push_back(std::isfinite(w) && w > 0.f ? w : 0.f);  // a light that measures nothing is not picked
    }
    return p;
}

}  // namespace

LightSampler::LightSampler(const std::vector<PathLight>& lights, float scene_radius_mm)
    : LightSampler(powers_of(lights, scene_radius_mm)) {}

LightSampler::LightSampler(std::vector<float> powers) : m_count(int(powers.size())) {
    if (powers.empty()) return;
    for (float& w : powers)
        if (!(std::isfinite(w) && w > 0.f)) w = 0.f;
    m_distribution = Distribution1D(powers);
    // Distribution1D falls back to uniform for all-zero weights; here that means no light.
    m_any = !m_distribution.is_zero();
}

LightSampler::Pick LightSampler::pick(float u) const {
    if (!m_any) return {};
    const Distribution1D::DiscreteSample s = m_distribution.sample_discrete(u);
    return {s.index, s.pmf, s.u_remapped};
}

float LightSampler::pmf(int index) const { return m_any ? m_distribution.pmf(index) : 0.f; }

}  // namespace voxray
