#include "voxray/colour/cie_lab_luv.h"

namespace voxray {

namespace {

// CIE 15:2004 as exact rationals: epsilon = (6/29)^3 and kappa = (29/3)^3. The rounded 0.008856
// and 903.3 leave a small jump in L* where the cube root meets the straight line.
constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;

// The cube root with its linear toe, for a ratio to the white (X/Xn, Y/Yn, Z/Zn).
double lab_f(double ratio) {
    return ratio > kEpsilon ? std::cbrt(ratio) : (kKappa * ratio + 16.0) / 116.0;
}

double lab_f_inverse(double f) {
    double cube = f * f * f;
    return cube > kEpsilon ? cube : (116.0 * f - 16.0) / kKappa;
}

double lightness(double y_ratio) { return 116.0 * lab_f(y_ratio) - 16.0; }

double y_ratio_from_lightness(double L) { return lab_f_inverse((L + 16.0) / 116.0); }

// The CIE 1976 UCS chromaticity u'v' of an XYZ.
struct UvPrime {
    double u = 0.0, v = 0.0;
};

UvPrime uv_prime(const Vec3d& xyz) {
    double denominator = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
    if (denominator == 0.0) return {};
    return {4.0 * xyz.x / denominator, 9.0 * xyz.y / denominator};
}

constexpr double kDegrees = 180.0 / kPi;

double hue_degrees(double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;  // achromatic: the formula's convention
    double h = std::atan2(b, a) * kDegrees;
    return h < 0.0 ? h + 360.0 : h;
}

double cos_deg(double degrees) { return std::cos(degrees / kDegrees); }

}  // namespace

Lab xyz_to_lab(const Vec3d& xyz, const Vec3d& white_xyz) {
    double fx = lab_f(xyz.x / white_xyz.x);
    double fy = lab_f(xyz.y / white_xyz.y);
    double fz = lab_f(xyz.z / white_xyz.z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Vec3d lab_to_xyz(const Lab& lab, const Vec3d& white_xyz) {
    double fy = (lab.L + 16.0) / 116.0;
    double fx = fy + lab.a / 500.0;
    double fz = fy - lab.b / 200.0;
    return white_xyz * Vec3d(lab_f_inverse(fx), lab_f_inverse(fy), lab_f_inverse(fz));
}

Luv xyz_to_luv(const Vec3d& xyz, const Vec3d& white_xyz) {
    double L = lightness(xyz.y / white_xyz.y);
    if (xyz.x + 15.0 * xyz.y + 3.0 * xyz.z == 0.0) return {};
    UvPrime c = uv_prime(xyz);
    UvPrime w = uv_prime(white_xyz);
    return {L, 13.0 * L * (c.u - w.u), 13.0 * L * (c.v - w.v)};
}

Vec3d luv_to_xyz(const Luv& luv, const Vec3d& white_xyz) {
    if (luv.L <= 0.0) return Vec3d(0.0);
    UvPrime w = uv_prime(white_xyz);
    double u = luv.u / (13.0 * luv.L) + w.u;
    double v = luv.v / (13.0 * luv.L) + w.v;
    double Y = white_xyz.y * y_ratio_from_lightness(luv.L);
    return Vec3d(Y * 9.0 * u / (4.0 * v), Y, Y * (12.0 - 3.0 * u - 20.0 * v) / (4.0 * v));
}

// The three steps of Sharma, Wu and Dalal (2005), section "Implementation".
double delta_e_2000(const Lab& first, const Lab& second) {
    constexpr double k25To7 = 6103515625.0;  // 25^7

    // Step 1: stretch a* so that near-neutral colours weigh less in chroma.
    double mean_chroma_ab = 0.5 * (std::hypot(first.a, first.b) + std::hypot(second.a, second.b));
    double mean_chroma_ab_7 = std::pow(mean_chroma_ab, 7.0);
    double G = 0.5 * (1.0 - std::sqrt(mean_chroma_ab_7 / (mean_chroma_ab_7 + k25To7)));
    double a1 = (1.0 + G) * first.a;
    double a2 = (1.0 + G) * second.a;
    double C1 = std::hypot(a1, first.b);
    double C2 = std::hypot(a2, second.b);
    double h1 = hue_degrees(first.b, a1);
    double h2 = hue_degrees(second.b, a2);

    // Step 2: differences. The hue difference goes the short way round and is 0 when either
    // colour is achromatic.
    double dL = second.L - first.L;
    double dC = C2 - C1;
    bool achromatic = C1 * C2 == 0.0;
    double dh = 0.0;
    if (!achromatic) {
        dh = h2 - h1;
        if (dh > 180.0) dh -= 360.0;
        else if (dh < -180.0) dh += 360.0;
    }
    double dH = 2.0 * std::sqrt(C1 * C2) * std::sin(0.5 * dh / kDegrees);

    // Step 3: weights at the mean colour. The mean hue also goes the short way.
    double L_mean = 0.5 * (first.L + second.L);
    double C_mean = 0.5 * (C1 + C2);
    double h_mean = h1 + h2;
    if (!achromatic) {
        if (std::abs(h1 - h2) <= 180.0) h_mean *= 0.5;
        else if (h_mean < 360.0) h_mean = 0.5 * (h_mean + 360.0);
        else h_mean = 0.5 * (h_mean - 360.0);
    }
    double T = 1.0 - 0.17 * cos_deg(h_mean - 30.0) + 0.24 * cos_deg(2.0 * h_mean) +
               0.32 * cos_deg(3.0 * h_mean + 6.0) - 0.20 * cos_deg(4.0 * h_mean - 63.0);
    double d_theta = 30.0 * std::exp(-std::pow((h_mean - 275.0) / 25.0, 2.0));
    double C_mean_7 = std::pow(C_mean, 7.0);
    double R_C = 2.0 * std::sqrt(C_mean_7 / (C_mean_7 + k25To7));
    double L_offset_sq = (L_mean - 50.0) * (L_mean - 50.0);
    double S_L = 1.0 + 0.015 * L_offset_sq / std::sqrt(20.0 + L_offset_sq);
    double S_C = 1.0 + 0.045 * C_mean;
    double S_H = 1.0 + 0.015 * C_mean * T;
    // Rotates chroma against hue differences in the blue region, where ellipses tilt.
    double R_T = -std::sin(2.0 * d_theta / kDegrees) * R_C;

    double l = dL / S_L, c = dC / S_C, h = dH / S_H;
    return std::sqrt(l * l + c * c + h * h + R_T * c * h);
}

}  // namespace voxray
