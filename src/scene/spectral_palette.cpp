#include "voxray/scene/spectral_palette.h"

#include "voxray/shading/bsdf/metals.h"

#include "voxray/colour/colour_spaces.h"
#include "voxray/colour/rgb_uplift.h"
#include "voxray/scene/render_scene.h"

namespace voxray {

namespace {

Vec3f channel_values(const Spectrum& s, const std::array<SpectralChannel, 3>& channels) {
    Vec3f v;
    for (int c = 0; c < 3; ++c) v[c] = float(channel_value(s, channels[size_t(c)]));
    return v;
}

// The uplift works on Rec.709; a working-space colour outside Rec.709's gamut is clipped to it
// (negative components to 0) -- the spectral mode cannot show what no reflectance reaches there.
// A working-space grey stays an exact grey (the uplift returns greys as constant spectra): the
// conversion's rounding would otherwise make it a nearly grey colour and fit a sigmoid to it.
Vec3d rec709_of(const Vec3f& rgb, const Mat3d& working_to_709) {
    if (rgb.r == rgb.g && rgb.g == rgb.b) return Vec3d(std::max(0.f, rgb.r));
    return glm::max(working_to_709 * Vec3d(rgb), Vec3d(0.0));
}

// Rec.709 of a reflectance seen in unit white light (D65).
Vec3d rgb_of_reflectance(const Spectrum& r) {
    return xyz_to_rgb(ColourSpace::linear_rec709) * reflectance_to_xyz(r, cie_illuminant(CieIlluminant::D65));
}

// B'_j = sum_k (C^-1)_kj B_k with B_k = P_k / sum P (P_k the lifted primaries) and C's columns
// the Rec.709 of the B_k: then rgb(B'_j) = e_j, and sum_j B'_j = sum_k B_k = 1 because C maps
// (1, 1, 1) to the white's (1, 1, 1).
std::array<Spectrum, 3> colour_map_basis() {
    std::array<Spectrum, 3> p = {uplift_reflectance(Vec3d(1, 0, 0)), uplift_reflectance(Vec3d(0, 1, 0)),
                                 uplift_reflectance(Vec3d(0, 0, 1))};
    std::array<double, Spectrum::kCount> sum{};
    for (const Spectrum& s : p)
        for (int i = 0; i < Spectrum::kCount; ++i) sum[size_t(i)] += s.samples()[size_t(i)];
    std::array<std::vector<std::pair<double, double>>, 3> tables;
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < Spectrum::kCount; ++i) {
            const double total = sum[size_t(i)];
            tables[size_t(k)].push_back({double(Spectrum::kFirstNm + i), total > 0 ? p[size_t(k)].samples()[size_t(i)] / total : 1.0 / 3.0});
        }
    std::array<Spectrum, 3> b;
    Mat3d C;
    for (int k = 0; k < 3; ++k) {
        b[size_t(k)] = Spectrum::from_table(tables[size_t(k)]);
        C[k] = rgb_of_reflectance(b[size_t(k)]);
    }
    const Mat3d inv = glm::inverse(C);
    std::array<Spectrum, 3> out;
    for (int j = 0; j < 3; ++j) {
        std::vector<std::pair<double, double>> table;
        for (int i = 0; i < Spectrum::kCount; ++i) {
            double v = 0.0;
            for (int k = 0; k < 3; ++k) v += b[size_t(k)].samples()[size_t(i)] * inv[j][k];
            table.push_back({double(Spectrum::kFirstNm + i), v});
        }
        out[size_t(j)] = Spectrum::from_table(table);
    }
    return out;
}

}  // namespace

double channel_value(const Spectrum& s, const SpectralChannel& c) {
    return c.nm1 > c.nm0 ? s.average(c.nm0, c.nm1) : s(c.nm0);
}

SpectralPalette::SpectralPalette(const RenderScene& scene)
    : m_base(scene_palette(scene)), m_white(uplift_emission(Vec3d(1.0))) {
    const FilmDesc& film = scene.desc.film;
    const Mat3d to_709 = conversion_matrix(film.working_space, ColourSpace::linear_rec709);
    auto reflectance = [&](const Vec3f& rgb, const std::shared_ptr<const Spectrum>& given) {
        return given ? *given : uplift_reflectance(rec709_of(rgb, to_709));
    };
    auto emission = [&](const Vec3f& rgb, const std::shared_ptr<const Spectrum>& given) {
        return given ? *given : uplift_emission(rec709_of(rgb, to_709));
    };
    m_background = emission(film.background, film.background_spectrum);
    for (const Light& l : scene.lights) m_lights.push_back(emission(l.color, l.spectrum));
    for (const VolumeObject& v : scene.volumes) {
        std::vector<Spectrum> points;
        for (const MaterialPoint& p : v.material.points()) points.push_back(reflectance(p.material.color, p.spectrum));
        m_volume_points.push_back(points);
        // Two-level objects: an object without its own material shares the volume's lifts.
        m_object_points.emplace_back();
        m_object_colors.emplace_back();
        if (!v.objects) continue;
        for (const ObjectDesc& o : v.objects->objects) {
            std::vector<Spectrum> own;
            if (o.material)
                for (const MaterialPoint& p : o.material->points()) own.push_back(reflectance(p.material.color, p.spectrum));
            m_object_points.back().push_back(o.material ? std::move(own) : points);
            m_object_colors.back().push_back(reflectance(o.color, o.color_spectrum));
        }
    }
    bool any_colour_map = false;
    for (const SurfaceObject& o : scene.surfaces.objects()) {
        m_surfaces.push_back(reflectance(o.material.color, o.color_spectrum));
        any_colour_map = any_colour_map || o.vertex_scalar != nullptr;
    }
    if (any_colour_map) m_colour_map_basis = colour_map_basis();
}

ScenePalette SpectralPalette::at(const std::array<SpectralChannel, 3>& channels) const {
    ScenePalette p = m_base;
    p.white = channel_values(m_white, channels);
    p.background = channel_values(m_background, channels);
    for (size_t i = 0; i < p.lights.size(); ++i) p.lights[i].color = channel_values(m_lights[i], channels);
    for (size_t v = 0; v < p.volume_materials.size(); ++v) {
        std::vector<MaterialPoint> points = p.volume_materials[v].points();
        for (size_t i = 0; i < points.size(); ++i) points[i].material.color = channel_values(m_volume_points[v][i], channels);
        p.volume_materials[v] = LinearMaterial(std::move(points));
        for (size_t o = 0; o < p.object_materials[v].size(); ++o) {
            std::vector<MaterialPoint> op = p.object_materials[v][o].points();
            for (size_t i = 0; i < op.size(); ++i) op[i].material.color = channel_values(m_object_points[v][o][i], channels);
            p.object_materials[v][o] = LinearMaterial(std::move(op));
            p.object_colors[v][o] = channel_values(m_object_colors[v][o], channels);
        }
    }
    glm::mat3 basis(0.f);
    for (int j = 0; j < 3; ++j) basis[j] = channel_values(m_colour_map_basis[size_t(j)], channels);
    for (size_t i = 0; i < p.surface_materials.size(); ++i) {
        p.surface_materials[i].color = channel_values(m_surfaces[i], channels);
        p.color_by_to_film[i] = basis;
        // A dispersive glass refracts each channel's wavelength by its own index (path mode
        // only reads it; the plastic coat keeps its d-line index).
        SurfaceMaterial& m = p.surface_materials[i];
        if (m.dispersion && m.model == SurfaceModel::dielectric) {
            for (int c = 0; c < 3; ++c) {
                const SpectralChannel& ch = channels[size_t(c)];
                const double nm = ch.nm1 > 0.0 ? 0.5 * (ch.nm0 + ch.nm1) : kDLineNm;  // unused channels: any index
                m.channel_ior[c] = float(m.dispersion->index(nm));
            }
            m.ior = m.channel_ior[0];
        }
        if (m.model == SurfaceModel::conductor && !m.metal.empty()) {
            for (int c = 0; c < 3; ++c) {
                const SpectralChannel& ch = channels[size_t(c)];
                const double nm = ch.nm1 > 0.0 ? 0.5 * (ch.nm0 + ch.nm1) : 550.0;  // unused channels: any index
                if (!conductor_ior_at(m.metal, nm, m.channel_metal_eta[c], m.channel_metal_k[c])) m.channel_metal_eta = Vec3f(0.f);
            }
        }
    }
    return p;
}

}  // namespace voxray
