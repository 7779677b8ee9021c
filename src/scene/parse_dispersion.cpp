#include "parse_dispersion.h"

#include "voxray/core/error.h"

namespace voxray::scene {

Dispersion parse_dispersion(TableReader r) {
    const int given = int(r.has("cauchy")) + int(r.has("sellmeier")) + int(r.has("glass"));
    if (given != 1)
        throw Error(r.loc(), "material.ior as a table gives one of cauchy = [A, B(, C)] (um^2, um^4), "
                             "sellmeier = { b = [B1, B2, B3], c = [C1, C2, C3] } (C in um^2) or glass = \"BK7\"");
    Dispersion d;
    const char* key = "cauchy";
    if (auto v = r.numbers("cauchy", 2, 3)) {
        d.form = Dispersion::Form::cauchy;
        for (size_t i = 0; i < v->size(); ++i) d.b[i] = (*v)[i];
    } else if (const toml::table* t = r.subtable("sellmeier")) {
        key = "sellmeier";
        TableReader s(*t, r.file(), "[material.ior.sellmeier]", {"b", "c"});
        auto b = s.numbers("b", 3, 3), c = s.numbers("c", 3, 3);
        if (!b || !c) s.fail(b ? "c" : "b", "is required: three Sellmeier coefficients (b unitless, c in um^2)");
        s.finish();
        d.form = Dispersion::Form::sellmeier;
        for (size_t i = 0; i < 3; ++i) d.b[i] = (*b)[i], d.c[i] = (*c)[i];
    } else {
        key = "glass";
        const std::string name = *r.string("glass");
        if (!named_glass(name, d)) {
            const std::string hint = did_you_mean(name, named_glasses());
            r.fail("glass", "unknown glass '" + name + "'" + (hint.empty() ? "" : " (" + hint + ")") + "; known: BK7, fused silica");
        }
    }
    r.finish();
    for (double nm = 380.0; nm <= 780.0; nm += 10.0) {
        const double n = d.index(nm);
        if (!(n > 1.0) || n > 10.0)
            r.fail(key, "gives an index of " + std::to_string(n) + " at " + std::to_string(int(nm)) +
                            " nm; a glass's index lies in (1, 10] over the visible range (coefficients in micrometres?)");
    }
    return d;
}

}  // namespace voxray::scene
