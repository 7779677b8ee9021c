// What a four-wavelength path reads besides the palette of its first three (Wilkie et al.
// 2014; colour/spectral_sampling.h hero_path_wavelengths): the scene's colours at the fourth
// wavelength, and how the four lanes become the film's colour. The path tracer then carries
// C = Vec4f from the camera to the lights (path_integrator.cpp) and returns film colour, so the
// renderer's films, half buffers and AOVs stay three-channel.
#pragma once

#include "voxray/core/math.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

struct HeroLanes {
    ScenePalette fourth;         // SpectralPalette::at the fourth wavelength (in every channel)
    glm::mat4x3 to_output{0.f};  // lanes -> the film's working space (white balance included)
    Vec4f white{0.f};            // unit white light per lane: what the albedo feature reflects
};

// A colour in the lanes C from the first three's value and the fourth lane's (its channel 0).
template <class C>
inline C lanes_of(const Vec3f& first, const Vec3f& fourth) {
    if constexpr (C::length() == 3) return first;
    else return C(first, fourth.x);
}

}  // namespace voxray
