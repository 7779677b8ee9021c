#include "voxray/film/film.h"

#include <algorithm>
#include <bit>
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

int Film::aov_words() const { return (m_aovs.depth ? 1 : 0) + (m_aovs.normal ? 3 : 0) + (m_aovs.object_id ? 1 : 0); }

namespace {
uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
float from_bits(uint32_t w) { return std::bit_cast<float>(w); }
}  // namespace

std::vector<uint32_t> Film::pack_aovs() const {
    std::vector<uint32_t> w;
    w.reserve(rgba.size() * size_t(aov_words()));
    for (size_t i = 0; i < rgba.size(); ++i) {
        if (m_aovs.depth) w.push_back(bits(depth[i]));
        if (m_aovs.normal)
            for (int c = 0; c < 3; ++c) w.push_back(bits(normal[i][c]));
        if (m_aovs.object_id) w.push_back(object_id[i]);
    }
    return w;
}

void Film::unpack_aovs(const std::vector<uint32_t>& w) {
    if (w.size() != rgba.size() * size_t(aov_words()))
        throw Error("AOV data of " + std::to_string(w.size()) + " words does not fit a " + std::to_string(m_width) + "x" +
                    std::to_string(m_height) + " film with " + std::to_string(aov_words()) + " words per pixel");
    size_t k = 0;
    for (size_t i = 0; i < rgba.size(); ++i) {
        if (m_aovs.depth) depth[i] = from_bits(w[k++]);
        if (m_aovs.normal)
            for (int c = 0; c < 3; ++c) normal[i][c] = from_bits(w[k++]);
        if (m_aovs.object_id) object_id[i] = w[k++];
    }
}

int Film::pixel_words() const {
    return 4 + aov_words() + (m_aovs.albedo ? 3 : 0) + (m_aovs.feature_normal ? 3 : 0) + 1;
}

void Film::pack_pixel(size_t i, uint32_t* w) const {
    for (int c = 0; c < 4; ++c) *w++ = bits(rgba[i][c]);
    if (m_aovs.depth) *w++ = bits(depth[i]);
    if (m_aovs.normal)
        for (int c = 0; c < 3; ++c) *w++ = bits(normal[i][c]);
    if (m_aovs.object_id) *w++ = object_id[i];
    if (m_aovs.albedo)
        for (int c = 0; c < 3; ++c) *w++ = bits(albedo[i][c]);
    if (m_aovs.feature_normal)
        for (int c = 0; c < 3; ++c) *w++ = bits(feature_normal[i][c]);
    *w = done[i];
}

void Film::unpack_pixel(size_t i, const uint32_t* w) {
    for (int c = 0; c < 4; ++c) rgba[i][c] = from_bits(*w++);
    if (m_aovs.depth) depth[i] = from_bits(*w++);
    if (m_aovs.normal)
        for (int c = 0; c < 3; ++c) normal[i][c] = from_bits(*w++);
    if (m_aovs.object_id) object_id[i] = *w++;
    if (m_aovs.albedo)
        for (int c = 0; c < 3; ++c) albedo[i][c] = from_bits(*w++);
    if (m_aovs.feature_normal)
        for (int c = 0; c < 3; ++c) feature_normal[i][c] = from_bits(*w++);
    done[i] = uint8_t(*w);
}

}  // namespace voxray
