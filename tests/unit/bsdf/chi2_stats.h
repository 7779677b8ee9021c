// The chi-square distribution's upper tail for the goodness-of-fit tests (chi2.h): the
// regularised incomplete gamma functions P(a, x) and Q(a, x) = 1 - P, by the series for
// x < a + 1 and by Lentz's continued fraction beyond (the classic split, where each converges
// fast), in double. The p-value of a statistic X with k degrees of freedom is Q(k/2, X/2).
#pragma once

#include <cmath>

namespace voxray::test {

namespace detail {
// exp(-x) x^a / Gamma(a), the common prefactor, in logs so a ~ 1e4 does not overflow.
inline double gamma_prefactor(double a, double x) { return std::exp(-x + a * std::log(x) - std::lgamma(a)); }
}  // namespace detail

// P(a, x) = gamma(a, x) / Gamma(a) by its power series; for x < a + 1.
inline double gamma_p_series(double a, double x) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return sum * detail::gamma_prefactor(a, x);
}

// Q(a, x) = Gamma(a, x) / Gamma(a) by its continued fraction (modified Lentz); for x >= a + 1.
inline double gamma_q_fraction(double a, double x) {
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 100000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-16) break;
    }
    return h * detail::gamma_prefactor(a, x);
}

inline double regularized_gamma_q(double a, double x) {
    if (x <= 0.0) return 1.0;
    return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

// P(X >= statistic) for X ~ chi^2 with dof degrees of freedom.
inline double chi2_p_value(double statistic, int dof) { return regularized_gamma_q(0.5 * dof, 0.5 * statistic); }

}  // namespace voxray::test
