#include "voxray/report/number_text.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace voxray::report {

std::string fmt(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    char s[64];
    std::snprintf(s, sizeof s, "%.*g", digits, v);
    return s;
}

std::string mm(double v) { return std::isfinite(v) ? fmt(v, 4) + " mm" : "n/a"; }

std::string percent(double fraction) { return std::isfinite(fraction) ? fmt(100.0 * fraction, 4) + " %" : "n/a"; }

std::string point_text(const Vec3d& p, int digits) {
    // A stream, not a chain of string +: GCC 12's -Wrestrict misfires on the chain.
    std::ostringstream s;
    s << "(" << fmt(p.x, digits) << ", " << fmt(p.y, digits) << ", " << fmt(p.z, digits) << ")";
    return s.str();
}

}  // namespace voxray::report
