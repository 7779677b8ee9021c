// CIE L*a*b* and the CIEDE2000 colour difference, written from G. Sharma, W. Wu, E. N. Dalal,
// "The CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
// mathematical observations", Color Res. Appl. 30 (2005), eqs. (1)-(19); tested against their
// Table 1 pairs in tests/unit/sweep/delta_e_test.cpp.
#include <algorithm>
#include <cmath>

#include "voxray/analysis/sweep.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double lab_f(double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

double pow7(double x) { const double x2 = x * x, x3 = x2 * x; return x3 * x3 * x; }

// Hue angle in degrees, [0, 360); 0 for the achromatic axis (eq. 7).
double hue(double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;
    const double h = std::atan2(b, a) / kDeg;
    return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

Lab lab_from_linear_srgb(const Vec3d& rgb) {
    const double X = 0.4124564 * rgb.r + 0.3575761 * rgb.g + 0.1804375 * rgb.b;
    const double Y = 0.2126729 * rgb.r + 0.7151522 * rgb.g + 0.0721750 * rgb.b;
    const double Z = 0.0193339 * rgb.r + 0.1191920 * rgb.g + 0.9503041 * rgb.b;
    const double fx = lab_f(X / 0.95047), fy = lab_f(Y / 1.0), fz = lab_f(Z / 1.08883);
    return Lab{116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double delta_e2000(const Lab& x, const Lab& y) {
    const double c1 = std::hypot(x.a, x.b), c2 = std::hypot(y.a, y.b);
    const double c_bar7 = pow7(0.5 * (c1 + c2));
    const double g = 0.5 * (1.0 - std::sqrt(c_bar7 / (c_bar7 + pow7(25.0))));  // eq. 3
    const double a1 = (1.0 + g) * x.a, a2 = (1.0 + g) * y.a;
    const double cp1 = std::hypot(a1, x.b), cp2 = std::hypot(a2, y.b);
    const double h1 = hue(x.b, a1), h2 = hue(y.b, a2);

    const double dL = y.L - x.L, dC = cp2 - cp1;
    double dh = 0.0;  // eq. 10
    if (cp1 * cp2 != 0.0) {
        dh = h2 - h1;
        if (dh > 180.0) dh -= 360.0;
        else if (dh < -180.0) dh += 360.0;
    }
    const double dH = 2.0 * std::sqrt(cp1 * cp2) * std::sin(0.5 * dh * kDeg);

    const double L_bar = 0.5 * (x.L + y.L), C_bar = 0.5 * (cp1 + cp2);
    double h_bar = h1 + h2;  // eq. 14
    if (cp1 * cp2 != 0.0) {
        if (std::abs(h1 - h2) <= 180.0) h_bar = 0.5 * (h1 + h2);
        else if (h1 + h2 < 360.0) h_bar = 0.5 * (h1 + h2 + 360.0);
        else h_bar = 0.5 * (h1 + h2 - 360.0);
    }
    const double T = 1.0 - 0.17 * std::cos((h_bar - 30.0) * kDeg) + 0.24 * std::cos(2.0 * h_bar * kDeg) +
                     0.32 * std::cos((3.0 * h_bar + 6.0) * kDeg) - 0.20 * std::cos((4.0 * h_bar - 63.0) * kDeg);
    const double d_theta = 30.0 * std::exp(-std::pow((h_bar - 275.0) / 25.0, 2.0));
    const double C_bar7 = pow7(C_bar);
    const double R_C = 2.0 * std::sqrt(C_bar7 / (C_bar7 + pow7(25.0)));
    const double l50 = (L_bar - 50.0) * (L_bar - 50.0);
    const double S_L = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
    const double S_C = 1.0 + 0.045 * C_bar;
    const double S_H = 1.0 + 0.015 * C_bar * T;
    const double R_T = -std::sin(2.0 * d_theta * kDeg) * R_C;
    const double l = dL / S_L, c = dC / S_C, h = dH / S_H;
    return std::sqrt(std::max(0.0, l * l + c * c + h * h + R_T * c * h));
}

ImageError compare_images(const Film& test, const Film& reference) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw Error("sweep: image is " + std::to_string(test.width()) + "x" + std::to_string(test.height()) +
                    " but the reference is " + std::to_string(reference.width()) + "x" +
                    std::to_string(reference.height()));
    ImageError e;
    double sq = 0.0, de = 0.0;
    const size_t n = test.rgba.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec3d a(Vec3f(test.rgba[i])), b(Vec3f(reference.rgba[i]));
        for (int c = 0; c < 3; ++c) {
            const double d = a[c] - b[c];
            sq += d * d;
            e.max_abs = std::max(e.max_abs, std::abs(d));
        }
        de += delta_e2000(lab_from_linear_srgb(glm::clamp(a, 0.0, 1.0)), lab_from_linear_srgb(glm::clamp(b, 0.0, 1.0)));
    }
    e.rmse = n ? std::sqrt(sq / double(3 * n)) : 0.0;
    e.mean_de2000 = n ? de / double(n) : 0.0;
    return e;
}

}  // namespace voxray
