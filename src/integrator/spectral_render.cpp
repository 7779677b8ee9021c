#include "spectral_render.h"

#include <algorithm>
#include <chrono>

#include <tbb/parallel_for.h>

#include "render_pass.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/scene/spectral_palette.h"
#include "voxray/shading/bsdf/bsdf_types.h"

namespace voxray {

bool has_rough_dispersive_glass(const RenderScene& scene) {
    for (const SurfaceObject& o : scene.surfaces.objects()) {
        const SurfaceMaterial& m = o.material;
        const float r = std::clamp(m.roughness, 0.f, 1.f);
        if (m.model == SurfaceModel::dielectric && m.dispersion && r * r >= kSmoothAlpha) return true;
    }
    return false;
}

RenderStats render_spectral(const RenderScene& scene, Film& film, const RenderOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    const FilmDesc& fd = scene.desc.film;
    const RenderBudget& b = options.budget;
    // Hero paths render progressively (progressive/spectral_passes.h); bins take every
    // sample of a bin in one pass, so they have no budget but the sample count.
    if (scene.desc.render.mode == RayMode::path && (b.seconds > 0 || b.noise > 0 || b.adaptive))
        throw Error("spectral paths in wavelength bins render a fixed sample count (--spp): --time, --noise and adaptive "
                    "sampling need film.spectral.sampling = \"hero\" (docs/spectral-paths.md)");
    const std::vector<SpectralPass> passes = plan_spectral_passes(fd.spectral, fd.spp, fd.seed);
    const SpectralPalette spectra(scene);

    std::vector<Vec3d> xyz(film.rgba.size(), Vec3d(0.0));
    Vec3d white(0.0);  // unit white light through the same passes and weights
    Film pass_film(film.width(), film.height(), film.aovs());
    Progress progress("render (spectral)", uint64_t(tile_count(film, options)) * passes.size(), "tiles", options.quiet);
    RenderStats stats;
    for (size_t k = 0; k < passes.size(); ++k) {
        const SpectralPass& pass = passes[k];
        const ScenePalette palette = spectra.at(pass.channels);
        Film& target = k == 0 ? film : pass_film;  // the first pass leaves its alpha and AOVs in `film`
        const RenderStats s =
            render_pass(scene, palette, target, options, SampleRange{pass.sample_begin, pass.sample_end}, progress);
        stats.tiles_done += s.tiles_done;
        stats.threads = s.threads;
        stats.cancelled = stats.cancelled || s.cancelled;
        stats.counters.add(s.counters);
        Mat3d weights(0.0);  // channel values -> XYZ, this pass's share of the pixel included
        for (int c = 0; c < 3; ++c) weights[c] = pass.channels[size_t(c)].xyz_weight * pass.share;
        white += weights * Vec3d(palette.white);
        tbb::parallel_for(size_t(0), xyz.size(), [&](size_t i) { xyz[i] += weights * Vec3d(Vec3f(target.rgba[i])); });
        if (s.cancelled) break;
    }
    progress.finish();
    stats.tiles_total = tile_count(film, options) * int(passes.size());

    // White balance onto D65 (as the Rec.709 matrices define it), then to the working space
    // (Bradford-adapted to its white: D65 white light stays (1, 1, 1) in ACEScg too).
    const Vec3d d65 = rgb_to_xyz(ColourSpace::linear_rec709) * Vec3d(1.0);
    const Vec3d balance = d65 / glm::max(white, Vec3d(1e-30));
    const Mat3d to_film = conversion_matrix(ColourSpace::cie_xyz_d65, fd.working_space);
    tbb::parallel_for(size_t(0), xyz.size(), [&](size_t i) {
        film.rgba[i] = Vec4f(Vec3f(to_film * (xyz[i] * balance)), film.rgba[i].a);
    });
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

}  // namespace voxray
