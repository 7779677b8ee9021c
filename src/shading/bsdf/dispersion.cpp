#include "voxray/shading/bsdf/dispersion.h"

#include <algorithm>
#include <cmath>

namespace voxray {

double Dispersion::index(double nm) const {
    const double l2 = (nm * 1e-3) * (nm * 1e-3);
    if (form == Form::cauchy) return b[0] + b[1] / l2 + b[2] / (l2 * l2);
    double n2 = 1.0;
    for (size_t i = 0; i < 3; ++i) n2 += b[i] * l2 / (l2 - c[i]);
    return std::sqrt(std::max(n2, 0.0));
}

const std::vector<std::string>& named_glasses() {
    static const std::vector<std::string> names = {"BK7", "fused silica"};
    return names;
}

bool named_glass(const std::string& name, Dispersion& out) {
    out.form = Dispersion::Form::sellmeier;
    if (name == "BK7") {  // Schott N-BK7 data sheet: n_d = 1.5168
        out.b = {1.03961212, 0.231792344, 1.01046945};
        out.c = {0.00600069867, 0.0200179144, 103.560653};
        return true;
    }
    if (name == "fused silica") {  // Malitson 1965: n_d = 1.4585
        out.b = {0.6961663, 0.4079426, 0.8974794};
        out.c = {0.0684043 * 0.0684043, 0.1162414 * 0.1162414, 9.896161 * 9.896161};
        return true;
    }
    return false;
}

}  // namespace voxray
