// Runs [[post]] steps on a film through OpenImageIO's ImageBufAlgo: make_kernel + convolve
// (smooth, edges, emboss), unsharp_mask (sharpen), median_filter (median), mad + clamp
// (brightness/contrast). By hand only what ImageBufAlgo lacks: the zero-sum kernels
// (post_kernels.cpp), the Sobel magnitude and the Laplacian's absolute value, the sRGB curve;
// the denoiser runs on the film's planes directly (denoise_atrous.h).
#include "voxray/post/apply_post.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <OpenImageIO/imagebufalgo.h>

#include "voxray/post/denoise_atrous.h"
#include "voxray/post/post_kernels.h"

namespace voxray {

using OIIO::ImageBuf;
namespace IBA = OIIO::ImageBufAlgo;

float srgb_encode(float x) {
    if (x < 0.f) return -srgb_encode(-x);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
}

float srgb_decode(float y) {
    if (y < 0.f) return -srgb_decode(-y);
    return y <= 0.04045f ? y / 12.92f : std::pow((y + 0.055f) / 1.055f, 2.4f);
}

namespace {

// The filter's input: straight RGB of the film, in the step's space, as a 3-channel float image.
ImageBuf film_to_rgb(const Film& film, PostStep::Space space) {
    ImageBuf img(OIIO::ImageSpec(film.width(), film.height(), 3, OIIO::TypeDesc::FLOAT));
    float* p = static_cast<float*>(img.localpixels());
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const Vec4f& c = film.rgba[i];
        const float unpremultiply = c.a > 0.f ? 1.f / c.a : 1.f;
        for (int ch = 0; ch < 3; ++ch) {
            const float straight = c[ch] * unpremultiply;
            p[i * 3 + size_t(ch)] = space == PostStep::Space::display ? srgb_encode(straight) : straight;
        }
    }
    return img;
}

void rgb_to_film(const ImageBuf& img, PostStep::Space space, Film& film) {
    const float* p = static_cast<const float*>(img.localpixels());
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        Vec4f& c = film.rgba[i];
        for (int ch = 0; ch < 3; ++ch) {
            const float v = p[i * 3 + size_t(ch)];
            c[ch] = (space == PostStep::Space::display ? srgb_decode(v) : v) * c.a;
        }
    }
}

ImageBuf kernel_image(const post::Kernel& k) {
    OIIO::ImageSpec spec(k.size, k.size, 1, OIIO::TypeDesc::FLOAT);
    spec.x = spec.full_x = -k.size / 2;  // centred on (0,0), as make_kernel makes them
    spec.y = spec.full_y = -k.size / 2;
    spec.full_width = spec.full_height = k.size;
    ImageBuf img(spec);
    img.set_pixels(img.roi(), OIIO::TypeDesc::FLOAT, k.w.data());
    return img;
}

void check(const ImageBuf& result, const PostStep& step) {
    if (result.has_error())
        throw Error(step.loc, std::string("post ") + post_kind_name(step.kind) + ": " + result.geterror());
}

// The kernel comes scaled, so convolve must not normalise it: convolve's `normalize` divides by
// the weight sum even when it is 0 (make_kernel skips zero-sum kernels; convolve does not).
ImageBuf correlate(const ImageBuf& src, const post::Kernel& k) {
    return IBA::convolve(src, kernel_image(k), /*normalize=*/false);
}

// src grown by r pixels on every side, the edge pixels repeated (a data window from -r).
// ImageBufAlgo::median_filter leaves pixels outside the data window out of its window, i.e.
// shrinks the window at borders (and takes the upper middle of an even count); run on this, it
// sees the clamp border every other filter has.
ImageBuf clamp_padded(const ImageBuf& src, int r) {
    const int w = src.spec().width, h = src.spec().height;
    OIIO::ImageSpec spec(w + 2 * r, h + 2 * r, 3, OIIO::TypeDesc::FLOAT);
    spec.x = spec.y = -r;
    ImageBuf padded(spec);
    const float* in = static_cast<const float*>(src.localpixels());
    float* out = static_cast<float*>(padded.localpixels());
    for (int y = 0; y < h + 2 * r; ++y)
        for (int x = 0; x < w + 2 * r; ++x) {
            const int sx = std::clamp(x - r, 0, w - 1), sy = std::clamp(y - r, 0, h - 1);
            for (int c = 0; c < 3; ++c) out[(size_t(y) * size_t(w + 2 * r) + size_t(x)) * 3 + size_t(c)] = in[(size_t(sy) * size_t(w) + size_t(sx)) * 3 + size_t(c)];
        }
    return padded;
}

ImageBuf edges(const ImageBuf& src, const PostStep& step) {
    if (step.edges == PostStep::EdgeMethod::laplacian) return IBA::abs(correlate(src, post::laplacian(step.size)));
    const ImageBuf gx = correlate(src, post::sobel_x(step.size));
    const ImageBuf gy = correlate(src, post::sobel_y(step.size));
    check(gx, step);
    check(gy, step);
    // |gradient| = sqrt(gx^2 + gy^2) per channel.
    return IBA::pow(IBA::add(IBA::mul(gx, gx), IBA::mul(gy, gy)), 0.5f);
}

ImageBuf run_step(const ImageBuf& src, const PostStep& step) {
    switch (step.kind) {
        case PostStep::Kind::brightness_contrast: {
            // Eq. (1): (p - 0.5) c + b + 0.5 = p c + (b + 0.5 - 0.5 c). The seed clamps every
            // value to [0,1]; so does the display space, before and after. Linear values keep
            // their range above 1 (it is HDR) and are only kept from going negative.
            const float c = float(step.contrast), offset = float(step.brightness + 0.5 - 0.5 * step.contrast);
            const bool display = step.space == PostStep::Space::display;
            const ImageBuf in = display ? IBA::clamp(src, 0.f, 1.f) : src;
            return IBA::clamp(IBA::mad(in, c, offset), 0.f, display ? 1.f : std::numeric_limits<float>::max());
        }
        case PostStep::Kind::smooth: {
            const char* name = step.smooth == PostStep::SmoothKernel::box ? "box" : "binomial";
            // make_kernel normalises to a sum of 1: eq. (2)'s division by the weight sum.
            return IBA::convolve(src, IBA::make_kernel(name, float(step.size), float(step.size)), /*normalize=*/false);
        }
        case PostStep::Kind::sharpen:
            // p + amount (p - binomial_blur(p)): the kernel (1 + amount) delta - amount B sums to 1.
            return IBA::unsharp_mask(src, "binomial", float(step.size), float(step.amount), 0.f);
        case PostStep::Kind::edges: return edges(src, step);
        case PostStep::Kind::emboss:
            // Mid-grey where flat: the response is in [-1,1], shifted by 0.5 as emboss filters are.
            return IBA::add(correlate(src, post::emboss(step.size, step.direction)), 0.5f);
        case PostStep::Kind::median:
            // Per channel (a marginal median) over the size x size window, borders clamped.
            return IBA::median_filter(clamp_padded(src, step.size / 2), step.size, step.size, src.roi());
        case PostStep::Kind::denoise: break;  // not an ImageBuf step: denoise_film
    }
    return src;
}

// The denoiser on straight colour (and its variance, / alpha^2), guided by the film's features.
void denoise_film(Film& film, const PostStep& step) {
    if (film.albedo.empty() || film.feature_normal.empty())
        throw Error(step.loc, "post denoise: the image has no albedo and normal features; the path tracer makes them "
                              "(render.mode = \"path\"), an EXR holds them as albedo.R/G/B and normal.X/Y/Z");
    DenoiseInput in;
    in.width = film.width(), in.height = film.height();
    in.colour.resize(film.rgba.size());
    in.albedo = film.albedo;
    in.normal = film.feature_normal;
    if (!film.variance.empty()) in.variance.resize(film.rgba.size());
    for (size_t i = 0; i < film.rgba.size(); ++i) {
        const float a = film.rgba[i].a, unpremultiply = a > 0.f ? 1.f / a : 1.f;
        in.colour[i] = Vec3f(film.rgba[i]) * unpremultiply;
        if (!in.variance.empty()) in.variance[i] = film.variance[i] * (unpremultiply * unpremultiply);
    }
    const std::vector<Vec3f> out = denoise_atrous(in, step.denoise);
    for (size_t i = 0; i < film.rgba.size(); ++i) film.rgba[i] = Vec4f(out[i] * film.rgba[i].a, film.rgba[i].a);
}

}  // namespace

const PostStep* find_denoise(const std::vector<PostStep>& steps) {
    for (const PostStep& step : steps)
        if (step.kind == PostStep::Kind::denoise) return &step;
    return nullptr;
}

void apply_post(const std::vector<PostStep>& steps, Film& film) {
    for (const PostStep& step : steps) {
        if (step.kind == PostStep::Kind::denoise) {
            denoise_film(film, step);
            continue;
        }
        const ImageBuf src = film_to_rgb(film, step.space);
        ImageBuf out = run_step(src, step);
        check(out, step);
        if (out.spec().format != OIIO::TypeDesc::FLOAT || !out.localpixels()) out = out.copy(OIIO::TypeDesc::FLOAT);
        rgb_to_film(out, step.space, film);
    }
}

}  // namespace voxray
