// A chi-square goodness-of-fit test of a direction sampler against its density (pbrt-v4's
// bsdfs_test.cpp and Mitsuba's chi2.py in spirit), reusable by any test that samples the sphere
// (BSDFs, phase functions, lights).
//
// The sphere is cut into n_theta x n_phi cells of a (theta, phi) grid about an axis, with theta
// warped as tan(theta / 2) = scale tan(pi x / 2), x in [0, 1]: scale = 1 is the uniform theta
// grid, a small scale packs half of the theta rows within 2 atan(scale) of the axis so that a
// sharp lobe (GGX alpha = 0.0025 is a few milliradians wide) spans many cells. N samples are
// histogrammed; each cell's expected count is N times the density integrated over the cell by
// adaptive Simpson in (x, y) with the warp's Jacobian. Samples that are invalid or come from a
// delta lobe are counted in one more cell whose expectation is N (1 - integral of the pdf), so
// the test also checks the sampled fraction outside the delta lobes. Cells expecting fewer than
// 5 are pooled; the statistic's p-value is the regularised upper incomplete gamma function.
//
// It fails when p < the Sidak-corrected alpha for the number of cases in the calling test, when
// the pdf integrates to more than 1 + 1e-2, when the sampled non-delta fraction differs from the
// pdf's integral by more than 5 sigma + 1e-3, or when more than 10 samples land where the pdf
// integrates to 0. The message gives the statistic, dof, p-value and the counts.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "voxray/core/math.h"
#include "voxray/core/rng.h"
#include "chi2_stats.h"

namespace voxray::test {

// What a sampler under test produced: a direction from a density, a delta-lobe direction
// (not histogrammed), or nothing.
struct Chi2Sample {
    enum Kind { invalid, delta, regular };
    Vec3f dir{0.f, 0.f, 1.f};
    Kind kind = invalid;
};

struct Chi2Options {
    int n_theta = 40, n_phi = 80;
    long samples = 200000;
    Vec3f axis{0.f, 0.f, 1.f};  // the theta = 0 pole of the grid
    double scale = 1.0;         // theta warp, see above
    double alpha = 0.01;        // significance before the Sidak correction
    int n_cases = 1;            // cases in the calling test (Sidak)
    uint64_t seed = 1, stream = 0;
};

struct Chi2Result {
    bool passed = false;
    double statistic = 0.0, p_value = 0.0, alpha_case = 0.0;
    int dof = 0;
    double pdf_integral = 0.0, regular_fraction = 0.0;
    long in_zero_cells = 0;
    std::string message;
};

// The warped (theta, phi) grid about an axis, in double.
class SphereGrid {
public:
    SphereGrid(const Vec3f& axis, double scale) : m_scale(scale) {
        m_n = glm::normalize(Vec3d(axis));
        const double sign = std::copysign(1.0, m_n.z);
        const double a = -1.0 / (sign + m_n.z), b = m_n.x * m_n.y * a;
        m_s = Vec3d(1.0 + sign * m_n.x * m_n.x * a, sign * b, -sign * m_n.x);
        m_t = Vec3d(b, sign + m_n.y * m_n.y * a, -m_n.y);
    }
    double theta(double x) const { return 2.0 * std::atan(m_scale * std::tan(0.5 * kPi * x)); }
    // With T = tan(theta / 2): cos theta = (1 - T^2) / (1 + T^2), sin theta = 2T / (1 + T^2), so a
    // direction costs one tan and one sincos (the integration calls this ~1e5 times per case).
    Vec3d direction(double x, double y) const {
        const double t = m_scale * std::tan(0.5 * kPi * x), d = 1.0 / (1.0 + t * t);
        const double cos_th = (1.0 - t * t) * d, sin_th = 2.0 * t * d, ph = 2.0 * kPi * y;
        return sin_th * (std::cos(ph) * m_s + std::sin(ph) * m_t) + cos_th * m_n;
    }
    // Solid angle per unit area of (x, y): sin(theta) dtheta/dx 2 pi, with
    // dtheta/dx = pi scale (1 + tan^2) / (1 + scale^2 tan^2), tan = tan(pi x / 2).
    double jacobian(double x) const {
        const double tn = std::tan(0.5 * kPi * x), t = m_scale * tn;
        const double sin_th = 2.0 * t / (1.0 + t * t);
        const double dtheta = kPi * m_scale * (1.0 + tn * tn) / (1.0 + t * t);
        return sin_th * dtheta * 2.0 * kPi;
    }
    // The inverse: (x, y) in [0, 1]^2 of a unit direction.
    void coords(const Vec3d& d, double& x, double& y) const {
        const double lx = glm::dot(d, m_s), ly = glm::dot(d, m_t), lz = glm::dot(d, m_n);
        const double r = std::sqrt(lx * lx + ly * ly);
        x = (2.0 / kPi) * std::atan2(r, m_scale * (1.0 + lz));  // tan(theta/2) = r / (1 + z)
        double ph = std::atan2(ly, lx);
        if (ph < 0.0) ph += 2.0 * kPi;
        y = ph / (2.0 * kPi);
    }

private:
    double m_scale;
    Vec3d m_n, m_s, m_t;
};

namespace detail {

// Adaptive 2D Simpson over [x0, x1] x [y0, y1] given the integrand on the 3 x 3 nodes: split
// into quarters (16 new nodes) until the quarters agree with the whole within 15 eps.
template <class F>
double simpson_cell(const F& f, double x0, double x1, double y0, double y1, const double c[3][3], double whole,
                    double eps, int depth) {
    double g[5][5];
    const double hx = (x1 - x0) / 4.0, hy = (y1 - y0) / 4.0;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            g[i][j] = (i % 2 == 0 && j % 2 == 0) ? c[i / 2][j / 2] : f(x0 + i * hx, y0 + j * hy);
    static constexpr double w[3] = {1.0, 4.0, 1.0};
    double parts[2][2], sum = 0.0;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
            double s = 0.0;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) s += w[i] * w[j] * g[2 * a + i][2 * b + j];
            parts[a][b] = s * (2.0 * hx) * (2.0 * hy) / 36.0;
            sum += parts[a][b];
        }
    if (depth <= 0 || std::abs(sum - whole) <= 15.0 * eps) return sum + (sum - whole) / 15.0;
    double total = 0.0;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
            double sub[3][3];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) sub[i][j] = g[2 * a + i][2 * b + j];
            total += simpson_cell(f, x0 + 2 * a * hx, x0 + (2 * a + 2) * hx, y0 + 2 * b * hy, y0 + (2 * b + 2) * hy,
                                  sub, parts[a][b], 0.5 * eps, depth - 1);
        }
    return total;
}

template <class F> double integrate_cell(const F& f, double x0, double x1, double y0, double y1, double eps) {
    double c[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c[i][j] = f(x0 + 0.5 * i * (x1 - x0), y0 + 0.5 * j * (y1 - y0));
    double whole = 0.0;
    static constexpr double w[3] = {1.0, 4.0, 1.0};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) whole += w[i] * w[j] * c[i][j];
    whole *= (x1 - x0) * (y1 - y0) / 36.0;
    return std::max(0.0, simpson_cell(f, x0, x1, y0, y1, c, whole, eps, 6));
}

}  // namespace detail

// sample(Rng&) -> Chi2Sample; pdf(const Vec3f& dir) -> density per steradian.
template <class SampleFn, class PdfFn>
Chi2Result chi2_test(const SampleFn& sample, const PdfFn& pdf, const Chi2Options& opt) {
    const SphereGrid grid(opt.axis, opt.scale);
    const int nx = opt.n_theta, ny = opt.n_phi, n_cells = nx * ny;
    const double n = double(opt.samples);

    std::vector<double> observed(n_cells + 1, 0.0), expected(n_cells + 1, 0.0);
    Rng rng(opt.seed, opt.stream, 0);
    long n_regular = 0;
    for (long k = 0; k < opt.samples; ++k) {
        const Chi2Sample s = sample(rng);
        if (s.kind != Chi2Sample::regular) {
            observed[n_cells] += 1.0;
            continue;
        }
        double x, y;
        grid.coords(glm::normalize(Vec3d(s.dir)), x, y);
        const int ix = std::clamp(int(x * nx), 0, nx - 1), iy = std::clamp(int(y * ny), 0, ny - 1);
        observed[ix * ny + iy] += 1.0;
        ++n_regular;
    }

    const auto integrand = [&](double x, double y) {
        const double j = grid.jacobian(x);
        return j > 0.0 ? double(pdf(Vec3f(grid.direction(x, y)))) * j : 0.0;  // the poles have j = 0
    };
    const double eps = 0.05 / n;  // a twentieth of a sample per cell
    double integral = 0.0;
    for (int ix = 0; ix < nx; ++ix)
        for (int iy = 0; iy < ny; ++iy) {
            const double m = detail::integrate_cell(integrand, double(ix) / nx, double(ix + 1) / nx, double(iy) / ny,
                                                    double(iy + 1) / ny, eps);
            expected[ix * ny + iy] = m * n;
            integral += m;
        }
    expected[n_cells] = std::max(0.0, 1.0 - integral) * n;

    Chi2Result r;
    r.pdf_integral = integral;
    r.regular_fraction = double(n_regular) / n;
    r.alpha_case = 1.0 - std::pow(1.0 - opt.alpha, 1.0 / opt.n_cases);

    // Pool the cells expecting < 5; a pool still below 5 joins the smallest remaining cell.
    std::vector<int> order(n_cells + 1);
    for (int i = 0; i <= n_cells; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
    double pool_o = 0.0, pool_e = 0.0;
    size_t first = 0;
    for (; first < order.size() && expected[order[first]] < 5.0; ++first) {
        const int c = order[first];
        if (expected[c] == 0.0) r.in_zero_cells += long(observed[c]);
        pool_o += observed[c];
        pool_e += expected[c];
    }
    std::vector<std::pair<double, double>> bins;  // (observed, expected)
    for (size_t k = first; k < order.size(); ++k) bins.emplace_back(observed[order[k]], expected[order[k]]);
    if (pool_e >= 5.0 || bins.empty()) {
        bins.emplace_back(pool_o, pool_e);
    } else {
        bins.front().first += pool_o;
        bins.front().second += pool_e;
    }
    for (const auto& [o, e] : bins)
        if (e > 0.0) r.statistic += (o - e) * (o - e) / e;
    r.dof = int(bins.size()) - 1;
    r.p_value = r.dof > 0 ? chi2_p_value(r.statistic, r.dof) : 1.0;

    const double sigma = std::sqrt(std::max(integral * (1.0 - integral), 0.0) / n);
    const double fraction_error = std::abs(r.regular_fraction - integral);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "chi2 = %.1f, dof = %d, p = %.3g (alpha per case %.3g); pdf integral = %.5f, sampled "
                  "non-delta fraction = %.5f (|diff| %.2g, 5 sigma %.2g), %ld samples in cells of zero pdf",
                  r.statistic, r.dof, r.p_value, r.alpha_case, integral, r.regular_fraction, fraction_error,
                  5.0 * sigma, r.in_zero_cells);
    r.message = buf;
    r.passed = r.p_value >= r.alpha_case && integral <= 1.0 + 1e-2 && fraction_error <= 5.0 * sigma + 1e-3 &&
               r.in_zero_cells <= 10;
    return r;
}

}  // namespace voxray::test
