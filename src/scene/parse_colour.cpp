#include "voxray/scene/parse_colour.h"

#include <cstdio>

#include "voxray/colour/colour_spaces.h"
#include "voxray/core/error.h"

namespace voxray::scene {

namespace {

std::string nm_text(double nm) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g nm", nm);
    return buf;
}

std::vector<std::pair<double, double>> read_table(TableReader& t, const char* key) {
    const toml::array* rows = t.array(key);
    std::vector<std::pair<double, double>> table;
    for (const toml::node& row : *rows) {
        const toml::array* pair = row.as_array();
        auto number = [&](size_t i) -> std::optional<double> {
            const toml::node* n = pair ? pair->get(i) : nullptr;
            if (!n) return std::nullopt;
            if (auto f = n->value_exact<double>()) return *f;
            if (auto k = n->value_exact<int64_t>()) return double(*k);
            return std::nullopt;
        };
        const auto nm = number(0), value = number(1);
        if (!pair || pair->size() != 2 || !nm || !value)
            throw Error(loc_of(row, t.file()), std::string(key) + ": each entry must be [nm, value] (two numbers)");
        if (!(*nm >= 300.0 && *nm <= 900.0))
            throw Error(loc_of(row, t.file()), std::string(key) + ": wavelength " + nm_text(*nm) + " is outside 300..900 nm");
        if (!std::isfinite(*value) || *value < 0.0)
            throw Error(loc_of(row, t.file()), std::string(key) + ": values must be finite and not negative");
        if (!table.empty() && !(*nm > table.back().first))
            throw Error(loc_of(row, t.file()), std::string(key) + ": wavelengths must increase (" + nm_text(*nm) + " after " +
                                                   nm_text(table.back().first) + ")");
        table.push_back({*nm, *value});
    }
    if (table.empty()) t.fail(key, "needs at least one [nm, value] pair");
    return table;
}

Spectrum read_spectrum(TableReader& t, ColourRole role) {
    const int given = int(t.has("spectrum")) + int(t.has("illuminant")) + int(t.has("blackbody"));
    if (given != 1) t.fail("spectrum", "give exactly one of spectrum = [[nm, value], ...], illuminant = \"D65\" or blackbody = K");
    Spectrum s;
    if (t.has("spectrum")) {
        s = Spectrum::from_table(read_table(t, "spectrum"));
    } else if (auto name = t.choice("illuminant", cie_illuminant_names())) {
        CieIlluminant which{};
        parse_cie_illuminant(*name, which);
        s = cie_illuminant(which);
    } else {
        s = blackbody(*t.number("blackbody", 1.0, 1e6));
    }
    if (role == ColourRole::emission) {
        if (!(emission_to_xyz(s).y > 0.0)) t.fail("spectrum", "has no luminance (all zero in 360..830 nm)");
        s = normalised_to_unit_luminance(s);
    }
    if (auto scale = t.number("scale", 0.0)) s *= *scale;
    return s;
}

}  // namespace

std::optional<ParsedColour> parse_colour(TableReader& r, const char* key, ColourRole role) {
    if (!r.has(key)) return std::nullopt;
    ParsedColour out;
    if (!r.table()[key].is_table()) {
        const Vec3d v = *r.vec3(key, true);
        if (glm::any(glm::lessThan(v, Vec3d(0.0)))) r.fail(key, "components must not be negative");
        out.rgb = Vec3f(v);
        return out;
    }
    TableReader t(*r.subtable(key), r.file(), key, {"spectrum", "illuminant", "blackbody", "scale"});
    const Spectrum s = read_spectrum(t, role);
    t.finish();
    const Vec3d xyz = role == ColourRole::emission ? emission_to_xyz(s) : reflectance_to_xyz(s, cie_illuminant(CieIlluminant::D65));
    out.rgb = Vec3f(xyz_to_rgb(ColourSpace::linear_rec709) * xyz);
    out.spectrum = std::make_shared<const Spectrum>(s);
    return out;
}

}  // namespace voxray::scene
