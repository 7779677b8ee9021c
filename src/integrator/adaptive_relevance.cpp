// The relevance map's filters (seed 000 §V): Gaussian blur and bilinear upsampling.
#include "voxray/integrator/relevance.h"

namespace voxray {

const char* name_of(RelevanceFunction f) {
    switch (f) {
    case RelevanceFunction::binary: return "binary";
    case RelevanceFunction::gradient: return "gradient";
    case RelevanceFunction::gradient_threshold: return "gradient_threshold";
    case RelevanceFunction::laplacian: return "laplacian";
    case RelevanceFunction::boundary: return "boundary";
    }
    return "binary";
}

float RelevanceMap::bilinear(float x, float y) const {
    const float fx = std::clamp(x - 0.5f, 0.f, float(width - 1));
    const float fy = std::clamp(y - 0.5f, 0.f, float(height - 1));
    const int x0 = std::min(int(fx), width - 1), y0 = std::min(int(fy), height - 1);
    const float tx = fx - float(x0), ty = fy - float(y0);
    const float a = at(x0, y0) + tx * (at(x0 + 1, y0) - at(x0, y0));
    const float b = at(x0, y0 + 1) + tx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
    return a + ty * (b - a);
}

std::vector<float> gaussian_taps(float sigma) {
    const int radius = std::max(1, int(std::ceil(3.f * sigma)));
    std::vector<float> w(size_t(2 * radius + 1));
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k) {
        const double v = std::exp(-0.5 * double(k) * double(k) / (double(sigma) * double(sigma)));
        w[size_t(k + radius)] = float(v);
        sum += v;
    }
    for (float& v : w) v = float(double(v) / sum);
    return w;
}

RelevanceMap gaussian_blur(const RelevanceMap& map, float sigma) {
    const std::vector<float> w = gaussian_taps(sigma);
    const int radius = int(w.size() / 2);
    RelevanceMap rows = map, out = map;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            double s = 0.0;
            for (int k = -radius; k <= radius; ++k) s += double(w[size_t(k + radius)]) * map.at(x + k, y);
            rows.sums[size_t(y) * size_t(map.width) + size_t(x)] = float(s);
        }
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            double s = 0.0;
            for (int k = -radius; k <= radius; ++k) s += double(w[size_t(k + radius)]) * rows.at(x, y + k);
            out.sums[size_t(y) * size_t(map.width) + size_t(x)] = float(s);
        }
    return out;
}

}  // namespace voxray
