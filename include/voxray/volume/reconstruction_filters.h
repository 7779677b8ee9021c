// The 1-D kernels behind the separable reconstruction filters, as the 4 weights of the taps at
// cell offsets -1, 0, 1, 2 for a fraction t in [0, 1], and their derivatives in t (for the
// "filter" gradient estimator: the analytic gradient of what value() reconstructs).
#pragma once

namespace voxray {

struct CubicWeights {
    float w[4];
};

// Uniform cubic B-spline: C2, approximating (at t = 0 the weights are 1/6, 4/6, 1/6, 0), so
// applied to raw voxels it smooths; applied to prefiltered coefficients it interpolates.
inline CubicWeights bspline_weights(float t) {
    const float t2 = t * t, t3 = t2 * t, s = 1.f - t;
    return {{s * s * s / 6.f, (3.f * t3 - 6.f * t2 + 4.f) / 6.f, (-3.f * t3 + 3.f * t2 + 3.f * t + 1.f) / 6.f, t3 / 6.f}};
}
inline CubicWeights bspline_derivative_weights(float t) {
    const float t2 = t * t, s = 1.f - t;
    return {{-0.5f * s * s, 1.5f * t2 - 2.f * t, -1.5f * t2 + t + 0.5f, 0.5f * t2}};
}

// Catmull-Rom (cardinal spline, tension 0.5): C1, interpolating, reproduces quadratics.
inline CubicWeights catmull_rom_weights(float t) {
    const float t2 = t * t, t3 = t2 * t;
    return {{0.5f * (-t3 + 2.f * t2 - t), 0.5f * (3.f * t3 - 5.f * t2 + 2.f), 0.5f * (-3.f * t3 + 4.f * t2 + t),
             0.5f * (t3 - t2)}};
}
inline CubicWeights catmull_rom_derivative_weights(float t) {
    const float t2 = t * t;
    return {{0.5f * (-3.f * t2 + 4.f * t - 1.f), 0.5f * (9.f * t2 - 10.f * t), 0.5f * (-9.f * t2 + 8.f * t + 1.f),
             0.5f * (3.f * t2 - 2.f * t)}};
}

// Mirror (whole-sample symmetric) extension of index a onto [0, n-1]: -1 -> 1, n -> n-2. The
// same boundary the B-spline prefilter assumes, so prefiltered data interpolates up to the faces.
inline int mirror_index(int a, int n) {
    if (n < 2) return 0;
    const int period = 2 * (n - 1);
    a = a < 0 ? -a : a;
    a %= period;
    return a < n ? a : period - a;
}

}  // namespace voxray
