// [volume.medium] -> MediumDesc (classify/medium.h); keys in docs/scene-format.md.
#include "voxray/classify/parse_classifiers.h"

#include "voxray/scene/parse_colour.h"
#include "voxray/scene/toml_reader.h"

namespace voxray {

using scene::TableReader;

namespace {

// An array of {value = .., <y_key> = ..} tables with strictly increasing values; `read_y` reads
// the y of one point.
template <class T, class ReadY>
PiecewiseLinear<T> parse_curve(TableReader& r, const char* key, const char* y_key, const char* example, ReadY&& read_y) {
    const toml::array* arr = r.array(key);
    if (!arr) r.fail(key, std::string("expected an array of points, e.g. ") + example);
    std::vector<typename PiecewiseLinear<T>::Point> points;
    int i = 0;
    for (const toml::node& n : *arr) {
        const std::string where = std::string("[volume.medium] ") + key + " point " + std::to_string(++i);
        const toml::table* t = n.as_table();
        if (!t) throw Error(scene::loc_of(n, r.file()), where + ": expected a table {value = .., " + y_key + " = ..}");
        TableReader p(*t, r.file(), where, {"value", y_key});
        auto value = p.number("value");
        if (!value) p.fail("value", "is required");
        if (!p.has(y_key)) p.fail(y_key, "is required");
        typename PiecewiseLinear<T>::Point pt{float(*value), read_y(p)};
        if (!points.empty() && !(points.back().value < pt.value))
            p.fail("value", "values must increase from one point to the next");
        p.finish();
        points.push_back(pt);
    }
    if (points.empty()) r.fail(key, std::string("needs at least one point, e.g. ") + example);
    return PiecewiseLinear<T>(std::move(points));
}

}  // namespace

MediumDesc parse_medium(const toml::table& table, const std::string& file) {
    TableReader r(table, file, "[volume.medium]",
                  {"density_scale", "phase", "g", "sigma_t", "albedo", "classification", "surface_scattering",
                   "surface_roughness", "surface_specular", "majorant_cell", "tracking", "absorption_length"});
    MediumDesc m;
    m.loc = r.loc();
    if (auto v = r.number("density_scale", 0.0, 1e9)) m.density_scale = float(*v);
    if (auto v = r.choice("phase", {"isotropic", "henyey-greenstein"}))
        m.phase = *v == "isotropic" ? PhaseKind::isotropic : PhaseKind::henyey_greenstein;
    if (r.has("g")) {
        const double g = *r.number("g");
        if (!(g > -1.0 && g < 1.0)) r.fail("g", "the Henyey-Greenstein asymmetry must lie in (-1, 1), got " + std::to_string(g));
        m.g = float(g);
        if (m.phase != PhaseKind::henyey_greenstein && m.g != 0.f)
            r.fail("g", "is the asymmetry of phase = \"henyey-greenstein\"; the isotropic phase function has none");
    }
    if (r.has("sigma_t"))
        m.sigma_t = parse_curve<float>(r, "sigma_t", "sigma_t", "sigma_t = [{value = 150, sigma_t = 0}, {value = 1500, sigma_t = 2}]",
                                       [](TableReader& p) { return float(*p.number("sigma_t", 0.0, 1e9)); });
    if (const toml::node* albedo = table.get("albedo"); albedo && albedo->is_array() && albedo->as_array()->size() > 0 &&
                                                        albedo->as_array()->get(0)->is_table()) {
        m.albedo = parse_curve<Vec3f>(r, "albedo", "color", "albedo = [{value = 0, color = [0.8, 0.7, 0.6]}]", [](TableReader& p) {
            const Vec3f c = scene::parse_colour(p, "color", scene::ColourRole::reflectance)->rgb;
            if (std::max({c.x, c.y, c.z}) > 1.f) p.fail("color", "an albedo lies in [0, 1] per channel");
            return c;
        });
    } else if (auto c = scene::parse_colour(r, "albedo", scene::ColourRole::reflectance)) {
        if (std::max({c->rgb.x, c->rgb.y, c->rgb.z}) > 1.f) r.fail("albedo", "an albedo lies in [0, 1] per channel");
        m.albedo = PiecewiseLinear<Vec3f>({{0.f, c->rgb}});
    }
    if (auto v = r.choice("classification", {"post", "pre"}))
        m.classification = *v == "pre" ? MediumClassification::pre : MediumClassification::post;
    if (auto v = r.number("surface_scattering", 0.0, 1e6)) m.surface_scattering = float(*v);
    if (auto v = r.number("surface_roughness", 0.0, 1.0)) m.surface_roughness = float(*v);
    if (auto v = r.number("surface_specular", 0.0, 1.0)) m.surface_specular = float(*v);
    if (auto v = r.integer("majorant_cell", 1, 64)) m.majorant_cell = int(*v);
    if (auto v = r.choice("tracking", {"auto", "delta", "analytic"})) {
        m.tracking = *v == "delta" ? MediumTracking::delta : *v == "analytic" ? MediumTracking::analytic : MediumTracking::automatic;
        if (m.tracking == MediumTracking::analytic && m.classification != MediumClassification::pre)
            r.fail("tracking", "\"analytic\" integrates a pre-classified sigma_t grid: add classification = \"pre\", or use \"delta\"");
    }
    if (auto v = r.number("absorption_length")) {
        if (!(*v > 0.0)) r.fail("absorption_length", "a coloured absorber's layer thickness (mm) must be > 0");
        for (const char* key : {"sigma_t", "albedo", "surface_scattering", "classification", "phase", "tracking"})
            if (r.has(key))
                r.fail(key, "a coloured absorber (absorption_length) takes its extinction from the opacity and the "
                            "material colour, and does not scatter: drop " + std::string(key));
        m.absorption_length = float(*v);
    }
    r.finish();
    return m;
}

}  // namespace voxray
