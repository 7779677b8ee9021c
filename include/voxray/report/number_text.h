// Numbers as the reports (compare, thickness, porosity, mill) print them in HTML and on the
// terminal: significant digits, units, "n/a" for what was not measured (NaN, infinity).
#pragma once

#include <string>

#include "voxray/core/math.h"

namespace voxray::report {

std::string fmt(double v, int digits = 4);     // "%.*g"; "n/a" when not finite
std::string mm(double v);                      // "0.1234 mm"
std::string percent(double fraction);          // 0.5 -> "50 %"
std::string point_text(const Vec3d& p, int digits = 5);  // "(x, y, z)", `digits` significant digits each

}  // namespace voxray::report
