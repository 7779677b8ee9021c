// Picks one light for next-event estimation with probability proportional to its power (pbrt's
// PowerLightSampler), so a dim fill light does not take half the shadow rays from the sun.
// Lights of zero power are never picked; with no power at all pick() returns index -1.
//
// The pmf is part of the light strategy's density: the integrator divides the sample by it and
// must use pmf(i) * light.pdf(p, w) wherever MIS needs the light's density (path_light.h).
#pragma once

#include <vector>

#include "voxray/core/distribution.h"
#include "voxray/shading/lights/path_light.h"

namespace voxray {

class LightSampler {
public:
    struct Pick {
        int index = -1;           // -1: no light to pick
        float pmf = 0.f;
        float u_remapped = 0.f;   // the rest of u, uniform in [0, 1) again
    };

    LightSampler() = default;
    // scene_radius_mm: the radius of a sphere around everything visible, which turns an
    // infinite light's radiance into a power comparable with the others'.
    LightSampler(const std::vector<PathLight>& lights, float scene_radius_mm);
    explicit LightSampler(std::vector<float> powers);  // the same, from the powers themselves

    Pick pick(float u) const;
    float pmf(int index) const;
    int size() const { return m_count; }
    bool empty() const { return !m_any; }

private:
    Distribution1D m_distribution;
    int m_count = 0;
    bool m_any = false;  // some light has power
};

}  // namespace voxray
