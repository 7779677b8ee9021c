#include "voxray/colour/rgb_uplift.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "voxray/colour/cie_lab_luv.h"
#include "voxray/colour/colour_spaces.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

constexpr double kSpanNm = Spectrum::kLastNm - Spectrum::kFirstNm;

double sigmoid(double z) {
    // z * z overflows long before the sigmoid stops being 0 or 1 to double precision.
    if (std::abs(z) > 1e100) return z > 0 ? 1.0 : 0.0;
    return 0.5 + z / (2.0 * std::sqrt(1.0 + z * z));
}

double sigmoid_derivative(double z) {
    if (std::abs(z) > 1e100) return 0.0;
    double q = 1.0 + z * z;
    return 1.0 / (2.0 * q * std::sqrt(q));
}

// The renderer's chain from a reflectance's samples to XYZ, as per-sample weights:
// reflectance_to_xyz(r, D65) = sum over i of r_i * weight_i.
struct UpliftModel {
    std::array<double, Spectrum::kCount> x;      // the wavelength of sample i mapped to [0, 1]
    std::array<Vec3d, Spectrum::kCount> weight;  // D65_i cmf_i / sum of D65 y bar
    Vec3d white;                                 // XYZ of r = 1: the Lab white
    Mat3d rgb_to_xyz, xyz_to_rgb;

    UpliftModel() {
        const Spectrum d65 = cie_illuminant(CieIlluminant::D65);
        // reflectance_to_xyz of the unit impulse at each sample gives exactly its weight.
        double luminance = spectrum_to_xyz(d65).y;
        white = Vec3d(0.0);
        for (int i = 0; i < Spectrum::kCount; ++i) {
            double nm = Spectrum::kFirstNm + i;
            x[i] = (nm - Spectrum::kFirstNm) / kSpanNm;
            weight[i] = d65.samples()[i] * cie_1931_xyz_bar(nm) / luminance;
            white += weight[i];
        }
        xyz_to_rgb = voxray::xyz_to_rgb(ColourSpace::linear_rec709);
        rgb_to_xyz = glm::inverse(xyz_to_rgb);  // exactly the inverse the round trip applies
    }
};

const UpliftModel& model() {
    static const UpliftModel m;
    return m;
}

Vec3d lab_vector(const Vec3d& xyz) {
    Lab lab = xyz_to_lab(xyz, model().white);
    return {lab.L, lab.a, lab.b};
}

// XYZ of the coefficients' reflectance, and its derivative: column j is d XYZ / d c_j.
Vec3d model_xyz(const Vec3d& c, Mat3d* jacobian) {
    const UpliftModel& m = model();
    Vec3d xyz(0.0), d0(0.0), d1(0.0), d2(0.0);
    for (int i = 0; i < Spectrum::kCount; ++i) {
        double x = m.x[i];
        double z = (c[0] * x + c[1]) * x + c[2];
        xyz += sigmoid(z) * m.weight[i];
        if (jacobian) {
            Vec3d dw = sigmoid_derivative(z) * m.weight[i];
            d0 += dw * (x * x);
            d1 += dw * x;
            d2 += dw;
        }
    }
    if (jacobian) *jacobian = Mat3d(d0, d1, d2);
    return xyz;
}

// d Lab / d XYZ by central differences of xyz_to_lab, so the Lab formula stays in one place;
// the Gauss-Newton step needs only a few digits of it.
Mat3d lab_jacobian(const Vec3d& xyz) {
    Mat3d out;
    for (int k = 0; k < 3; ++k) {
        double h = 1e-6 * std::max(std::abs(xyz[k]), 1e-3);
        Vec3d up = xyz, down = xyz;
        up[k] += h;
        down[k] -= h;
        out[k] = (lab_vector(up) - lab_vector(down)) / (2.0 * h);
    }
    return out;
}

double squared(const Vec3d& v) { return glm::dot(v, v); }

// Levenberg-Marquardt on the Lab residual towards `target_lab`, starting from `c`.
// Returns the final squared residual.
double solve_towards(const Vec3d& target_lab, Vec3d& c, double tolerance, int max_iterations) {
    Mat3d jacobian_xyz;
    Vec3d xyz = model_xyz(c, &jacobian_xyz);
    Vec3d residual = lab_vector(xyz) - target_lab;
    double cost = squared(residual);
    double damping = 1e-3;
    for (int iteration = 0; iteration < max_iterations && cost > tolerance * tolerance; ++iteration) {
        Mat3d J = lab_jacobian(xyz) * jacobian_xyz;
        Mat3d JtJ = glm::transpose(J) * J;
        Vec3d gradient = glm::transpose(J) * residual;
        bool improved = false;
        while (!improved && damping < 1e12) {
            Mat3d A = JtJ;
            for (int k = 0; k < 3; ++k) A[k][k] += damping * std::max(JtJ[k][k], 1e-12);
            Vec3d trial = c - glm::inverse(A) * gradient;
            Mat3d trial_jacobian;
            Vec3d trial_xyz = model_xyz(trial, &trial_jacobian);
            Vec3d trial_residual = lab_vector(trial_xyz) - target_lab;
            double trial_cost = squared(trial_residual);
            if (std::isfinite(trial_cost) && trial_cost < cost) {
                c = trial;
                xyz = trial_xyz;
                jacobian_xyz = trial_jacobian;
                residual = trial_residual;
                cost = trial_cost;
                damping = std::max(damping / 10.0, 1e-9);
                improved = true;
            } else {
                damping *= 10.0;
            }
        }
        if (!improved) break;  // no step reduces the residual: as close as this start gets
    }
    return cost;
}

void require_finite_non_negative(const Vec3d& rgb, const char* what) {
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(rgb[k]) || rgb[k] < 0.0) {
            std::ostringstream msg;
            msg << what << ": expected finite, non-negative linear Rec.709 components, got (" << rgb.r << ", "
                << rgb.g << ", " << rgb.b << ")";
            throw Error(msg.str());
        }
}

// The fitted reflectance of a colour with any non-negative components, scaled down into [0, 1]
// and back up; greys exactly.
Spectrum scaled_fit(const Vec3d& rgb) {
    if (rgb.r == rgb.g && rgb.g == rgb.b) return Spectrum(rgb.r);
    double m = std::max({rgb.r, rgb.g, rgb.b});
    if (m <= 1.0) return fit_sigmoid_polynomial(rgb).sampled();
    return fit_sigmoid_polynomial(rgb / m).sampled() * m;
}

}  // namespace

double SigmoidPolynomial::operator()(double nm) const {
    double x = (nm - Spectrum::kFirstNm) / kSpanNm;
    return sigmoid((c0 * x + c1) * x + c2);
}

Spectrum SigmoidPolynomial::sampled() const {
    std::array<std::pair<double, double>, Spectrum::kCount> pairs;
    for (int i = 0; i < Spectrum::kCount; ++i) {
        double nm = Spectrum::kFirstNm + i;
        pairs[i] = {nm, (*this)(nm)};
    }
    return Spectrum::from_table(pairs);
}

SigmoidPolynomial fit_sigmoid_polynomial(const Vec3d& rgb, double* rgb_error) {
    for (int k = 0; k < 3; ++k)
        if (!(rgb[k] >= 0.0 && rgb[k] <= 1.0)) {
            std::ostringstream msg;
            msg << "fit_sigmoid_polynomial: expected linear Rec.709 components in [0, 1], got (" << rgb.r
                << ", " << rgb.g << ", " << rgb.b << ")";
            throw Error(msg.str());
        }
    const UpliftModel& m = model();
    Vec3d target_xyz = m.rgb_to_xyz * rgb;
    // Continuation: the constant 0.5 (c = 0) is the start, and the target moves from its XYZ to
    // the colour's in steps (along a straight line in XYZ, so every step is a colour between two
    // reachable ones), each solve starting where the last ended. A saturated target straight from
    // c = 0 sends Gauss-Newton off where the sigmoid is flat.
    Vec3d c(0.0);
    Vec3d start_xyz = model_xyz(c, nullptr);
    constexpr int kSteps = 8;
    for (int step = 1; step <= kSteps; ++step) {
        double t = double(step) / kSteps;
        bool last = step == kSteps;
        Vec3d target_lab = lab_vector(glm::mix(start_xyz, target_xyz, t));
        solve_towards(target_lab, c, last ? 1e-9 : 1e-3, last ? 100 : 10);
    }
    SigmoidPolynomial fit{c[0], c[1], c[2]};
    if (rgb_error) {
        Vec3d back = m.xyz_to_rgb * reflectance_to_xyz(fit.sampled(), cie_illuminant(CieIlluminant::D65));
        Vec3d diff = glm::abs(back - rgb);
        *rgb_error = std::max({diff.r, diff.g, diff.b});
    }
    return fit;
}

Spectrum uplift_reflectance(const Vec3d& rgb) {
    require_finite_non_negative(rgb, "uplift_reflectance");
    return scaled_fit(rgb);
}

Spectrum uplift_emission(const Vec3d& rgb) {
    require_finite_non_negative(rgb, "uplift_emission");
    static const Spectrum unit_d65 = normalised_to_unit_luminance(cie_illuminant(CieIlluminant::D65));
    return scaled_fit(rgb) * unit_d65;
}

}  // namespace voxray
