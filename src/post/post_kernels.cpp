// Sobel, Laplacian and emboss kernels at 3x3, 5x5, 7x7 (see post/post_kernels.h for the formulas).
#include "voxray/post/post_kernels.h"

#include <cmath>

namespace voxray::post {

namespace {

// Zero-sum kernel -> divided by its positive weights (eq. (2) cannot divide by a zero sum).
Kernel scaled_by_positive_sum(Kernel k) {
    float positive = 0.f;
    for (float v : k.w) positive += v > 0.f ? v : 0.f;
    for (float& v : k.w) v /= positive;
    return k;
}

Kernel outer(const std::vector<float>& across, const std::vector<float>& down) {
    Kernel k;
    k.size = int(across.size());
    k.w.resize(across.size() * down.size());
    for (size_t j = 0; j < down.size(); ++j)
        for (size_t i = 0; i < across.size(); ++i) k.w[j * across.size() + i] = across[i] * down[j];
    return k;
}

// binomial_row(n-2) convolved with (-1, 0, 1): the central-difference derivative, smoothed.
std::vector<float> derivative_row(int n) {
    const std::vector<float> b = binomial_row(n - 2);
    std::vector<float> d(size_t(n), 0.f);
    for (int k = 0; k < n; ++k) {
        const float left = k - 2 >= 0 ? b[size_t(k - 2)] : 0.f;
        const float right = k < n - 2 ? b[size_t(k)] : 0.f;
        d[size_t(k)] = left - right;
    }
    return d;
}

}  // namespace

std::vector<float> binomial_row(int n) {
    std::vector<float> row{1.f};
    for (int m = 1; m < n; ++m) {
        std::vector<float> next(row.size() + 1, 0.f);
        for (size_t i = 0; i < row.size(); ++i) {
            next[i] += row[i];
            next[i + 1] += row[i];
        }
        row = next;
    }
    return row;
}

Kernel sobel_x(int size) { return scaled_by_positive_sum(outer(derivative_row(size), binomial_row(size))); }
Kernel sobel_y(int size) { return scaled_by_positive_sum(outer(binomial_row(size), derivative_row(size))); }

Kernel laplacian(int size) {
    static const float four_neighbour[3][3] = {{0, 1, 0}, {1, -4, 1}, {0, 1, 0}};
    const Kernel smooth = outer(binomial_row(size - 2), binomial_row(size - 2));
    Kernel k;
    k.size = size;
    k.w.assign(size_t(size * size), 0.f);
    for (int y = 0; y < size - 2; ++y)
        for (int x = 0; x < size - 2; ++x)
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    k.w[size_t((y + a) * size + (x + b))] += four_neighbour[a][b] * smooth.w[size_t(y * (size - 2) + x)];
    return scaled_by_positive_sum(k);
}

Kernel emboss(int size, PostStep::Direction from) {
    // Towards the light, in picture coordinates (x right, y down), indexed by Direction.
    static const int towards[8][2] = {{0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}};
    const int lx = towards[int(from)][0], ly = towards[int(from)][1];
    Kernel k;
    k.size = size;
    k.w.resize(size_t(size * size));
    const int r = size / 2;
    for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) {
            const int d = -(i * lx + j * ly);
            k.w[size_t((j + r) * size + (i + r))] = float((d > 0) - (d < 0));
        }
    return scaled_by_positive_sum(k);
}

}  // namespace voxray::post
