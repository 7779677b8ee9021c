// The scene's colours as spectra, for the spectral mode: each colour the scene gave as a
// spectrum is used as given; each RGB colour is lifted once per render, reflectances (materials,
// surfaces) by the Jakob-Hanika fit and emitters (lights, background) as that reflectance times
// unit-luminance D65 (colour/rgb_uplift.h). at() evaluates all of them for one pass's three
// channels. Colour maps (per-vertex scalars, [mesh.color_by]) are computed per hit in RGB, so
// they are lifted linearly: the map's colour times a basis of three spectra that reproduce
// the Rec.709 primaries exactly and sum to the constant 1 (white stays white).
#pragma once

#include <array>
#include <vector>

#include "voxray/colour/spectral_sampling.h"
#include "voxray/colour/spectrum.h"
#include "voxray/scene/scene_palette.h"

namespace voxray {

class SpectralPalette {
public:
    explicit SpectralPalette(const RenderScene& scene);

    ScenePalette at(const std::array<SpectralChannel, 3>& channels) const;
    const Spectrum& white() const { return m_white; }  // unit white light: D65 with Y = 1

private:
    ScenePalette m_base;  // the scene's palette: everything but the colours is kept
    Spectrum m_white, m_background;
    std::vector<Spectrum> m_lights;
    std::vector<std::vector<Spectrum>> m_volume_points;  // per volume, per material control point
    std::vector<std::vector<std::vector<Spectrum>>> m_object_points;  // per volume, per object, per point
    std::vector<std::vector<Spectrum>> m_object_colors;               // per volume, per object
    std::vector<Spectrum> m_surfaces;
    std::array<Spectrum, 3> m_colour_map_basis;
};

// A spectrum's value in one channel: its mean over the channel's interval, or at its wavelength.
double channel_value(const Spectrum& s, const SpectralChannel& c);

}  // namespace voxray
