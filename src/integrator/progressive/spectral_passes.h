// Spectral paths in the progressive renderer (film.colour = "spectral", hero sampling): a pass
// of n samples per pixel is n renders of one sample each, sample s with the palette of its own
// four wavelengths (colour/spectral_sampling.h hero_path_wavelengths, which does not depend on
// the sample count), each path turning its four lanes into the film's working space itself
// (path/hero_lanes.h). So the half buffers hold film colour as for RGB paths, and budgets,
// adaptive sampling, the error estimate and resume work unchanged.
//
// The conversion uses one fixed white balance: the expected XYZ of unit white light through
// the plan, i.e. the observer integrated against the white over the range (exact, not
// sampled). The spectral mode has always balanced by the white of the very wavelengths a
// pixel took instead (then a white surface in white light is white at any sample count, and
// coloured ones carry only their own spectral noise): extend_white_balance() gives, per sample count
// n, the matrix that turns the first onto the second, which resolve_state applies per pixel.
#pragma once

#include <memory>
#include <vector>

#include "../render_pass.h"
#include "voxray/integrator/progressive.h"
#include "voxray/camera/camera.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/scene/spectral_palette.h"

namespace voxray {

class SpectralPathPasses {
public:
    SpectralPathPasses(const RenderScene& scene, const Camera& camera);

    // Renders samples [first, first + n) of every pixel -- with `pixels`, of each active pixel
    // from its own first sample on -- into `target`: the mean of the samples in the film's
    // working space (rgba, and the denoiser's albedo and normal features), the first sample's
    // other AOVs. `scratch` is a film of the same size and AOVs. A cancelled pass leaves in
    // `target` what its whole samples (or its first sample's finished tiles) made.
    RenderStats render(Film& target, Film& scratch, const RenderOptions& options, int first, int n,
                       const PassPixels* pixels, Progress& progress) const;

    // table[n] for every sample count n up to `samples` (table[0] the identity): the
    // correction a pixel of n samples takes at resolve (see above). Extends `table`, one
    // sample's white per new entry.
    void extend_white_balance(WhiteBalanceTable& table, int samples) const;

private:
    HeroWavelengths wavelengths(int sample) const;
    // Lane values -> working-space RGB, with the fixed white balance.
    glm::dmat4x3 to_film(const HeroWavelengths& w) const;
    RenderStats render_sample(Film& out, const RenderOptions& options, int sample, const PassPixels* pixels,
                              Progress& progress) const;

    const RenderScene& m_scene;
    const Camera& m_camera;
    SpectralPalette m_spectra;
    bool m_rotated_sets;
    glm::dmat3 m_xyz_to_film;    // XYZ (D65) -> the working space
    glm::dvec3 m_fixed_balance;  // D65 over the plan's expected white, per XYZ component
};

}  // namespace voxray
