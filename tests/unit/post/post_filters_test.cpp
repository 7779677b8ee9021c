// apply_post against images filtered here by explicit loops, with the kernels written out as
// literals (not taken from post/post_kernels.h), so a wrong kernel, scale, border or space in
// the filter code shows up as a figure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "voxray/post/apply_post.h"

using namespace voxray;

namespace {

constexpr int kW = 9, kH = 8;

// A deterministic pseudo-random opaque image in [0,1].
Film noise_film(int w = kW, int h = kH) {
    Film f(w, h, AovSet{});
    uint32_t s = 12345;
    for (Vec4f& p : f.rgba) {
        for (int c = 0; c < 3; ++c) {
            s = s * 1664525u + 1013904223u;
            p[c] = float(s >> 8) / float(1u << 24);
        }
        p.a = 1.f;
    }
    return f;
}

// The clamp border: the edge pixel repeats.
float at(const Film& f, int x, int y, int c) {
    x = std::clamp(x, 0, f.width() - 1);
    y = std::clamp(y, 0, f.height() - 1);
    return f.rgba[f.pixel_index(x, y)][c];
}

using Weight = std::function<float(int i, int j)>;

// q(x,y) = scale * sum_{i,j} w(i,j) p(x+i, y+j): eq. (2) with its division folded into scale.
float correlate(const Film& f, int x, int y, int c, int size, const Weight& w, float scale) {
    const int r = size / 2;
    double sum = 0;
    for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) sum += double(w(i, j)) * at(f, x + i, y + j, c);
    return float(sum * scale);
}

PostStep step(PostStep::Kind kind, int size, PostStep::Space space = PostStep::Space::linear) {
    PostStep s;
    s.kind = kind;
    s.size = size;
    s.space = space;
    return s;
}

// Largest |got - want(x,y,c)| over the image's RGB; alpha must stay as it was.
double max_error(const Film& in, const PostStep& s, const std::function<float(int, int, int)>& want) {
    Film out = in;
    apply_post({s}, out);
    double e = 0;
    for (int y = 0; y < in.height(); ++y)
        for (int x = 0; x < in.width(); ++x) {
            for (int c = 0; c < 3; ++c)
                e = std::max(e, double(std::abs(out.rgba[out.pixel_index(x, y)][c] - want(x, y, c))));
            EXPECT_EQ(out.rgba[out.pixel_index(x, y)].a, in.rgba[in.pixel_index(x, y)].a);
        }
    return e;
}

const float kBinomial5[5] = {1, 4, 6, 4, 1};
const float kBinomial7[7] = {1, 6, 15, 20, 15, 6, 1};

}  // namespace

TEST(PostFilters, BoxSmooth5x5IsTheMeanOf25) {
    const Film f = noise_film();
    PostStep s = step(PostStep::Kind::smooth, 5);
    const double e = max_error(f, s, [&](int x, int y, int c) {
        return correlate(f, x, y, c, 5, [](int, int) { return 1.f; }, 1.f / 25.f);
    });
    std::printf("box 5x5: max |error| %.3g\n", e);
    EXPECT_LT(e, 2e-6);
}

TEST(PostFilters, GaussianSmooth7x7IsTheBinomialDividedByItsSum) {
    const Film f = noise_film();
    PostStep s = step(PostStep::Kind::smooth, 7);
    s.smooth = PostStep::SmoothKernel::binomial;
    const double e = max_error(f, s, [&](int x, int y, int c) {
        return correlate(f, x, y, c, 7, [](int i, int j) { return kBinomial7[i + 3] * kBinomial7[j + 3]; }, 1.f / 4096.f);
    });
    std::printf("binomial 7x7: max |error| %.3g\n", e);
    EXPECT_LT(e, 2e-6);
}

TEST(PostFilters, Sharpen5x5AddsTheDifferenceFromTheBinomialBlur) {
    const Film f = noise_film();
    PostStep s = step(PostStep::Kind::sharpen, 5);
    s.amount = 1.5;
    const double e = max_error(f, s, [&](int x, int y, int c) {
        const float blur =
            correlate(f, x, y, c, 5, [](int i, int j) { return kBinomial5[i + 2] * kBinomial5[j + 2]; }, 1.f / 256.f);
        const float p = at(f, x, y, c);
        return p + 1.5f * (p - blur);
    });
    std::printf("sharpen 5x5: max |error| %.3g\n", e);
    EXPECT_LT(e, 4e-6);
}

TEST(PostFilters, Sobel5x5IsTheGradientMagnitudeOverThePositiveWeights) {
    const Film f = noise_film();
    // OpenCV's 5x5 Sobel: derivative (-1 -2 0 2 1) across, smoothing (1 4 6 4 1) down; the
    // positive weights sum to 3 * 16 = 48.
    const float deriv[5] = {-1, -2, 0, 2, 1};
    PostStep s = step(PostStep::Kind::edges, 5);
    const double e = max_error(f, s, [&](int x, int y, int c) {
        const float gx = correlate(f, x, y, c, 5, [&](int i, int j) { return deriv[i + 2] * kBinomial5[j + 2]; }, 1.f / 48.f);
        const float gy = correlate(f, x, y, c, 5, [&](int i, int j) { return kBinomial5[i + 2] * deriv[j + 2]; }, 1.f / 48.f);
        return std::sqrt(gx * gx + gy * gy);
    });
    std::printf("sobel 5x5: max |error| %.3g\n", e);
    EXPECT_LT(e, 2e-6);
}

TEST(PostFilters, SobelOfAUnitStepIsOneAtEverySize) {
    for (int size : {3, 5, 7}) {
        Film f(16, 16, AovSet{});
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) f.rgba[f.pixel_index(x, y)] = x < 8 ? Vec4f(0, 0, 0, 1) : Vec4f(1, 1, 1, 1);
        apply_post({step(PostStep::Kind::edges, size)}, f);
        const int r = size / 2;
        float peak = 0;
        for (int x = 0; x < 16; ++x) peak = std::max(peak, f.rgba[f.pixel_index(x, 8)].r);
        // A window straddling the step sees the derivative weights of one side only: peak 1 at x = 7, 8.
        EXPECT_NEAR(peak, 1.f, 1e-6) << size;
        EXPECT_NEAR(f.rgba[f.pixel_index(8 - r - 1, 8)].r, 0.f, 1e-6) << size;
    }
}

TEST(PostFilters, Laplacian3x3IsTheFourNeighbourKernelAbsolute) {
    const Film f = noise_film();
    PostStep s = step(PostStep::Kind::edges, 3);
    s.edges = PostStep::EdgeMethod::laplacian;
    const float k[3][3] = {{0, 1, 0}, {1, -4, 1}, {0, 1, 0}};
    const double e = max_error(f, s, [&](int x, int y, int c) {
        return std::abs(correlate(f, x, y, c, 3, [&](int i, int j) { return k[j + 1][i + 1]; }, 1.f / 4.f));
    });
    std::printf("laplacian 3x3: max |error| %.3g\n", e);
    EXPECT_LT(e, 2e-6);
}

TEST(PostFilters, EmbossIsTheClassicKernelPlusMidGrey) {
    const Film f = noise_film();
    // 3x3, light from the top left: [-1 -1 0; -1 0 1; 0 1 1], positive sum 3.
    const float k[3][3] = {{-1, -1, 0}, {-1, 0, 1}, {0, 1, 1}};
    const double e3 = max_error(f, step(PostStep::Kind::emboss, 3), [&](int x, int y, int c) {
        return 0.5f + correlate(f, x, y, c, 3, [&](int i, int j) { return k[j + 1][i + 1]; }, 1.f / 3.f);
    });
    // 7x7, light from the east: +1 on the left half, -1 on the right; positive sum 3 * 7.
    PostStep s7 = step(PostStep::Kind::emboss, 7);
    s7.direction = PostStep::Direction::e;
    const double e7 = max_error(f, s7, [&](int x, int y, int c) {
        return 0.5f + correlate(f, x, y, c, 7, [](int i, int) { return float((i < 0) - (i > 0)); }, 1.f / 21.f);
    });
    std::printf("emboss 3x3 nw: max |error| %.3g, 7x7 e: %.3g\n", e3, e7);
    EXPECT_LT(e3, 2e-6);
    EXPECT_LT(e7, 2e-6);
}

TEST(PostFilters, Median5x5IsTheMiddleOfTheSortedNeighbourhood) {
    const Film f = noise_film();
    const double e = max_error(f, step(PostStep::Kind::median, 5), [&](int x, int y, int c) {
        std::vector<float> v;
        for (int j = -2; j <= 2; ++j)
            for (int i = -2; i <= 2; ++i) v.push_back(at(f, x + i, y + j, c));
        std::sort(v.begin(), v.end());
        return v[12];
    });
    std::printf("median 5x5: max |error| %.3g\n", e);
    EXPECT_EQ(e, 0.0);
}

TEST(PostFilters, BordersClampTheEdgePixel) {
    // One bright corner pixel under a 5x5 box: the clamped window sees it 3 x 3 times (9/25);
    // a mirrored border would give 4/25, a zero border 1/25.
    Film f(6, 6, AovSet{});
    for (Vec4f& p : f.rgba) p = Vec4f(0, 0, 0, 1);
    f.rgba[0] = Vec4f(1, 1, 1, 1);
    apply_post({step(PostStep::Kind::smooth, 5)}, f);
    std::printf("corner under 5x5 box: %.6f (clamp 0.36, mirror 0.16, zero 0.04)\n", f.rgba[0].r);
    EXPECT_NEAR(f.rgba[0].r, 9.f / 25.f, 1e-6);
    EXPECT_NEAR(f.rgba[f.pixel_index(2, 0)].r, 3.f / 25.f, 1e-6);
}

TEST(PostFilters, BrightnessContrastIsEquationOneClampedInDisplay) {
    const Film f = noise_film();
    PostStep s = step(PostStep::Kind::brightness_contrast, 3, PostStep::Space::display);
    s.brightness = 0.1;
    s.contrast = 1.8;
    const double e_display = max_error(f, s, [&](int x, int y, int c) {
        const float old = std::clamp(srgb_encode(at(f, x, y, c)), 0.f, 1.f);
        return srgb_decode(std::clamp((old - 0.5f) * 1.8f + 0.1f + 0.5f, 0.f, 1.f));
    });
    s.space = PostStep::Space::linear;
    const double e_linear = max_error(f, s, [&](int x, int y, int c) {
        return std::max((at(f, x, y, c) - 0.5f) * 1.8f + 0.1f + 0.5f, 0.f);
    });
    std::printf("brightness/contrast: max |error| display %.3g, linear %.3g\n", e_display, e_linear);
    EXPECT_LT(e_display, 2e-6);
    EXPECT_LT(e_linear, 2e-6);
    // Identity at brightness 0, contrast 1 (in display, for values already in [0,1]).
    Film g = f;
    PostStep id = step(PostStep::Kind::brightness_contrast, 3, PostStep::Space::display);
    apply_post({id}, g);
    for (size_t i = 0; i < f.rgba.size(); ++i) EXPECT_NEAR(g.rgba[i].r, f.rgba[i].r, 2e-6);
}

TEST(PostFilters, DisplaySpaceFiltersTheEncodedValues) {
    // A black/white step smoothed 3x3: display averages sRGB code values and decodes, linear
    // averages light. They differ by far more than rounding.
    Film f(8, 4, AovSet{});
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) f.rgba[f.pixel_index(x, y)] = x < 4 ? Vec4f(0.02f, 0.02f, 0.02f, 1) : Vec4f(0.8f, 0.8f, 0.8f, 1);
    Film lin = f, disp = f;
    apply_post({step(PostStep::Kind::smooth, 3, PostStep::Space::linear)}, lin);
    apply_post({step(PostStep::Kind::smooth, 3, PostStep::Space::display)}, disp);
    const size_t i = f.pixel_index(3, 1);  // one column of white in its window
    const float want_linear = (2 * 0.02f + 0.8f) / 3.f;
    const float want_display = srgb_decode((2 * srgb_encode(0.02f) + srgb_encode(0.8f)) / 3.f);
    std::printf("step edge: linear %.6f (want %.6f), display %.6f (want %.6f)\n", lin.rgba[i].r, want_linear,
                disp.rgba[i].r, want_display);
    EXPECT_NEAR(lin.rgba[i].r, want_linear, 1e-6);
    EXPECT_NEAR(disp.rgba[i].r, want_display, 1e-6);
    EXPECT_GT(std::abs(lin.rgba[i].r - disp.rgba[i].r), 0.05f);
    // Where the window is flat both leave the film as it was.
    EXPECT_NEAR(disp.rgba[f.pixel_index(0, 0)].r, 0.02f, 1e-6);
}

TEST(PostFilters, AlphaIsUntouchedAndColourIsFilteredStraight) {
    // Constant straight colour under varying coverage: filtering un-premultiplied colour keeps
    // it constant; filtering the premultiplied values would not.
    Film f = noise_film();
    for (Vec4f& p : f.rgba) {
        const float a = 0.2f + 0.8f * p.g;
        p = Vec4f(0.6f * a, 0.3f * a, 0.1f * a, a);
    }
    const Film before = f;
    apply_post({step(PostStep::Kind::smooth, 5, PostStep::Space::display)}, f);
    double e = 0;
    for (size_t i = 0; i < f.rgba.size(); ++i) {
        EXPECT_EQ(f.rgba[i].a, before.rgba[i].a);
        e = std::max(e, double(std::abs(f.rgba[i].r / f.rgba[i].a - 0.6f)));
    }
    std::printf("straight colour after smoothing: max |error| %.3g\n", e);
    EXPECT_LT(e, 1e-5);
    // A fully transparent pixel stays transparent black, even under emboss's mid-grey.
    Film t(4, 4, AovSet{});
    apply_post({step(PostStep::Kind::emboss, 3)}, t);
    for (const Vec4f& p : t.rgba) EXPECT_EQ(p, Vec4f(0.f));
}

TEST(PostFilters, SrgbCurveRoundTrips) {
    double e = 0;
    for (float x : {-0.5f, 0.f, 0.001f, 0.0031308f, 0.18f, 0.5f, 1.f, 4.f}) e = std::max(e, double(std::abs(srgb_decode(srgb_encode(x)) - x)));
    EXPECT_LT(e, 1e-5);
    EXPECT_NEAR(srgb_encode(0.18f), 0.46135f, 1e-4);
}
