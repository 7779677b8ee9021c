#include "voxray/film/film.h"

#include <algorithm>
#include <limits>

#include "voxray/core/error.h"

namespace voxray {

Film::Film(int width, int height, AovSet aovs) : m_width(width), m_height(height), m_aovs(aovs) {
    if (width <= 0 || height <= 0) throw Error("film size must be positive, got " +
                                               std::to_string(width) + "x" + std::to_string(height));
    const size_t n = size_t(width) * size_t(height);
    rgba.assign(n, Vec4f(0.f));
    done.assign(n, 0);
    if (aovs.depth) depth.assign(n, kInfinity);
    if (aovs.normal) normal.assign(n, Vec3f(0.f));
    if (aovs.object_id) object_id.assign(n, 0u);
    if (aovs.albedo) albedo.assign(n, Vec3f(0.f));
    if (aovs.feature_normal) feature_normal.assign(n, Vec3f(0.f));
    if (aovs.variance) variance.assign(n, Vec3f(std::numeric_limits<float>::quiet_NaN()));
}

bool Film::complete() const {
    return std::all_of(done.begin(), done.end(), [](uint8_t d) { return d != 0; });
}

}  // namespace voxray
