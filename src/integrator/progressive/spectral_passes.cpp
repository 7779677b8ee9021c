#include "spectral_passes.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "../path/hero_lanes.h"
#include "../path/path_integrator.h"
#include "../spectral_render.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/spectrum.h"

namespace voxray {

namespace {

Vec3d d65_xyz() { return rgb_to_xyz(ColourSpace::linear_rec709) * Vec3d(1.0); }

// Lane -> XYZ of one sample: column c is lane c's weight.
glm::dmat4x3 lane_weights(const HeroWavelengths& w) {
    glm::dmat4x3 m(0.0);
    for (int c = 0; c < kPathWavelengths; ++c) m[c] = w.channels[size_t(c)].xyz_weight;
    return m;
}

glm::dvec4 lane_white(const Spectrum& white, const HeroWavelengths& w) {
    glm::dvec4 v;
    for (int c = 0; c < kPathWavelengths; ++c) v[c] = channel_value(white, w.channels[size_t(c)]);
    return v;
}

}  // namespace

SpectralPathPasses::SpectralPathPasses(const RenderScene& scene, const Camera& camera)
    : m_scene(scene), m_camera(camera), m_spectra(scene), m_rotated_sets(has_rough_dispersive_glass(scene)) {
    const FilmDesc& fd = scene.desc.film;
    m_xyz_to_film = conversion_matrix(ColourSpace::cie_xyz_d65, fd.working_space);
    // The plan's expected white: every lane's wavelength is uniform over the range and weighs
    // the observer times a quarter of it, so the four sum to the observer's integral
    // against the white over the range (a 0.05 nm midpoint sum: the tables are linear in 5 nm).
    const double lo = fd.spectral.lo_nm, hi = fd.spectral.hi_nm;
    const int steps = std::max(1, int(std::ceil((hi - lo) / 0.05)));
    const double h = (hi - lo) / steps;
    Vec3d white(0.0);
    for (int i = 0; i < steps; ++i) {
        const double nm = lo + (i + 0.5) * h;
        white += cie_1931_xyz_bar(nm) * m_spectra.white()(nm);
    }
    white *= h / d65_luminance_integral();
    m_fixed_balance = d65_xyz() / glm::max(white, Vec3d(1e-30));
}

HeroWavelengths SpectralPathPasses::wavelengths(int sample) const {
    const FilmDesc& fd = m_scene.desc.film;
    return hero_path_wavelengths(fd.spectral, sample, fd.seed, m_rotated_sets);
}

glm::dmat4x3 SpectralPathPasses::to_film(const HeroWavelengths& w) const {
    Mat3d balance(0.0);
    for (int c = 0; c < 3; ++c) balance[c][c] = m_fixed_balance[c];
    return m_xyz_to_film * balance * lane_weights(w);
}

void SpectralPathPasses::extend_white_balance(WhiteBalanceTable& table, int samples) const {
    if (table.empty()) table.per_count.push_back(glm::dmat3(1.0));
    const glm::dmat3 from_film = glm::inverse(m_xyz_to_film);
    for (int n = int(table.size()); n <= samples; ++n) {
        const HeroWavelengths w = wavelengths(n - 1);
        table.white_sum += lane_weights(w) * lane_white(m_spectra.white(), w);
        // The balance by these n samples' own white, over the fixed one.
        const Vec3d exact = d65_xyz() / glm::max(table.white_sum / double(n), Vec3d(1e-30));
        Mat3d ratio(0.0);
        for (int c = 0; c < 3; ++c) ratio[c][c] = exact[c] / m_fixed_balance[c];
        table.per_count.push_back(m_xyz_to_film * ratio * from_film);
    }
}

RenderStats SpectralPathPasses::render_sample(Film& out, const RenderOptions& options, int sample, const PassPixels* pixels,
                                              Progress& progress) const {
    // The path carries all four wavelengths and returns film colour (path/hero_lanes.h).
    const HeroWavelengths w = wavelengths(sample);
    const ScenePalette palette = m_spectra.at(w.first_three());
    HeroLanes lanes{m_spectra.at(w.fourth()), glm::mat4x3(to_film(w)), Vec4f(lane_white(m_spectra.white(), w))};
    const std::unique_ptr<Integrator> path = make_path_integrator(m_scene, m_camera, palette, &lanes);
    return render_pass(m_scene, palette, out, options, SampleRange{sample, sample + 1}, progress, pixels, path.get());
}

RenderStats SpectralPathPasses::render(Film& target, Film& scratch, const RenderOptions& options, int first, int n,
                                       const PassPixels* pixels, Progress& progress) const {
    const size_t count = target.rgba.size();
    const bool albedo = !target.albedo.empty(), normal = !target.feature_normal.empty();
    // The pixels of this pass, grouped by their next sample index: an adaptive pass's active
    // pixels share one unless a resumed render woke stopped ones (then each group is rendered
    // with its own wavelengths). Without `pixels`, one group from `first`.
    std::vector<int> starts;
    if (pixels) {
        for (size_t i = 0; i < count; ++i)
            if ((*pixels->active)[i]) starts.push_back((*pixels->first_sample)[i]);
        std::sort(starts.begin(), starts.end());
        starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    } else {
        starts.push_back(first);
    }
    std::vector<glm::dvec4> sum(count, glm::dvec4(0.0));
    std::vector<glm::dvec3> albedo_sum(albedo ? count : 0, glm::dvec3(0.0)), normal_sum(normal ? count : 0, glm::dvec3(0.0));
    std::vector<uint8_t> group(pixels ? count : 0);
    std::vector<int> sample_of(pixels ? count : 0);
    RenderStats stats;
    int whole = 0;  // samples of every pixel finished
    bool first_render = true;
    for (int j = 0; j < n && !stats.cancelled; ++j) {
        for (const int start : starts) {
            const int sample = start + j;
            PassPixels sub;
            if (pixels) {
                for (size_t i = 0; i < count; ++i) {
                    group[i] = (*pixels->active)[i] && (*pixels->first_sample)[i] == start;
                    sample_of[i] = sample;
                }
                sub = PassPixels{&group, &sample_of};
            }
            // The first render goes into the target itself: it leaves the first sample's AOVs.
            Film& out = first_render ? target : scratch;
            const RenderStats s = render_sample(out, options, sample, pixels ? &sub : nullptr, progress);
            stats.counters.add(s.counters);
            stats.threads = s.threads;
            // A cut-short sample counts only if it is the pass's first (its finished tiles are
            // then the picture).
            if (s.cancelled && !first_render) {
                stats.cancelled = true;
                break;
            }
            tbb::parallel_for(size_t(0), count, [&](size_t i) {
                if (pixels ? !group[i] : !out.done[i]) return;
                sum[i] += glm::dvec4(out.rgba[i]);
                if (albedo) albedo_sum[i] += glm::dvec3(out.albedo[i]);
                if (normal) normal_sum[i] += glm::dvec3(out.feature_normal[i]);
            });
            if (s.cancelled) {
                stats.cancelled = true;
                stats.tiles_done = s.tiles_done;
                break;
            }
            first_render = false;
        }
        if (!stats.cancelled) whole = j + 1;
    }
    // The mean of the whole samples; a first sample cut short keeps its finished tiles.
    const int taken = whole > 0 ? whole : 1;
    tbb::parallel_for(size_t(0), count, [&](size_t i) {
        if (pixels && !(*pixels->active)[i]) return;
        if (whole == 0 && !target.done[i]) return;
        target.rgba[i] = Vec4f(sum[i] / double(taken));
        if (albedo) target.albedo[i] = Vec3f(albedo_sum[i] / double(taken));
        if (normal) target.feature_normal[i] = Vec3f(normal_sum[i] / double(taken));
    });
    if (!stats.cancelled || whole > 0) stats.tiles_done = tile_count(target, options);
    stats.tiles_total = tile_count(target, options);
    return stats;
}

}  // namespace voxray
