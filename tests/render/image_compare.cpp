#include "image_compare.h"

#include <cmath>
#include <cstdio>

#include <OpenImageIO/imageio.h>

#include "voxray/core/error.h"

namespace voxray::test_images {

std::string ImageDifference::describe() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "RMSE %.5f, max abs %.4f, %.3f%% of pixels off by > %.3f", rmse, max_abs,
                  100.0 * frac_over, threshold);
    return buf;
}

LinearImage read_exr(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 4) throw Error(path + ": expected RGBA");
    LinearImage img;
    img.width = spec.width;
    img.height = spec.height;
    std::vector<float> all(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
        throw Error(path + ": " + in->geterror());
    const int r = spec.channelindex("R"), g = spec.channelindex("G"), b = spec.channelindex("B"),
              a = spec.channelindex("A");
    if (r < 0 || g < 0 || b < 0 || a < 0) throw Error(path + ": no R, G, B, A channels");
    img.rgba.resize(size_t(spec.width) * spec.height);
    for (size_t i = 0; i < img.rgba.size(); ++i) {
        const float* px = &all[i * spec.nchannels];
        img.rgba[i] = Vec4f(px[r], px[g], px[b], px[a]);
    }
    return img;
}

void write_exr(const LinearImage& image, const std::string& path) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return;
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
    if (out->open(path, spec)) {
        out->write_image(OIIO::TypeDesc::FLOAT, image.rgba.data());
        out->close();
    }
}

ImageDifference compare(const LinearImage& a, const LinearImage& b, double threshold) {
    ImageDifference d;
    d.threshold = threshold;
    if (a.width != b.width || a.height != b.height) {
        d.rmse = d.max_abs = d.frac_over = INFINITY;
        return d;
    }
    double sum = 0.0;
    size_t over = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        double worst = 0.0;
        for (int c = 0; c < 4; ++c) {
            const double e = std::abs(double(a.rgba[i][c]) - double(b.rgba[i][c]));
            sum += e * e;
            worst = std::max(worst, e);
        }
        d.max_abs = std::max(d.max_abs, worst);
        over += worst > threshold;
    }
    d.rmse = std::sqrt(sum / (4.0 * double(a.rgba.size())));
    d.frac_over = double(over) / double(a.rgba.size());
    return d;
}

LinearImage difference_image(const LinearImage& a, const LinearImage& b) {
    LinearImage d = a;
    for (size_t i = 0; i < d.rgba.size() && i < b.rgba.size(); ++i)
        d.rgba[i] = Vec4f(glm::abs(Vec3f(a.rgba[i]) - Vec3f(b.rgba[i])), 1.f);
    return d;
}

}  // namespace voxray::test_images
