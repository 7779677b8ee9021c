// The film: what the integrator writes per pixel. Colour is scene-linear RGB in the scene's
// working space (Film::space: linear Rec.709 unless the scene asks for ACEScg), premultiplied by
// alpha coverage; AOVs beside it. Conversion to display happens only on output
// (film/image_output.h), never here (STYLE habit 8).
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/colour/colour_spaces.h"
#include "voxray/core/math.h"

namespace voxray {

// Which arbitrary output variables a render keeps besides colour. A PNG needs none of them, so
// the film allocates only what the output asks for ("model no more than a scene needs").
struct AovSet {
    bool depth = false;      // camera-ray distance to the first significant hit (mm), inf if none
    bool normal = false;     // world-space unit normal at that hit, 0 if none
    bool object_id = false;  // id of the object hit first (0 = background, 1.. = scene objects)
    // The path tracer's denoiser features (docs/denoising.md): the albedo and the shading normal
    // at the first non-specular event of the camera path, averaged over the pixel's samples, and
    // the estimated variance of the pixel's mean per RGB channel (NaN: no estimate yet).
    bool albedo = false;
    bool feature_normal = false;
    bool variance = false;
};

class Film {
public:
    Film() = default;
    Film(int width, int height, AovSet aovs);

    int width() const { return m_width; }
    int height() const { return m_height; }
    const AovSet& aovs() const { return m_aovs; }
    size_t pixel_index(int x, int y) const { return size_t(y) * size_t(m_width) + size_t(x); }

    // The RGB space of rgba: the scene's working space. Whoever fills rgba sets it; the writers
    // read it (EXR chromaticities, the OCIO input colour space of PNG/TIFF/JPEG) and never
    // convert the values, so a film in ACEScg is written as ACEScg.
    ColourSpace space = ColourSpace::linear_rec709;
    // Premultiplied scene-linear RGB (in `space`) and alpha (coverage/opacity) in [0,1].
    std::vector<Vec4f> rgba;
    std::vector<float> depth;         // empty unless aovs.depth
    std::vector<Vec3f> normal;        // empty unless aovs.normal
    std::vector<uint32_t> object_id;  // empty unless aovs.object_id
    std::vector<Vec3f> albedo;          // empty unless aovs.albedo
    std::vector<Vec3f> feature_normal;  // empty unless aovs.feature_normal (not unit: an average)
    std::vector<Vec3f> variance;        // empty unless aovs.variance
    // 1 where the pixel has been rendered; a Ctrl-C'd render saves only those (the rest stays
    // transparent black) under a ".partial" name.
    std::vector<uint8_t> done;

    bool complete() const;

    // The AOVs bit for bit as 32-bit words, aov_words() per pixel, pixel after pixel: what a
    // progressive render's resume state keeps of its first pass (integrator/progressive.h).
    int aov_words() const;
    std::vector<uint32_t> pack_aovs() const;
    void unpack_aovs(const std::vector<uint32_t>& words);  // throws if the size does not fit

    // Every channel a render pass writes of one pixel (rgba, the AOVs, the denoiser's features
    // and done; not the variance, which comes from the passes' sums) as pixel_words() 32-bit
    // words, bit for bit: what the ranks of a distributed render send each other
    // (distributed/shared_pass.h).
    int pixel_words() const;
    void pack_pixel(size_t index, uint32_t* out) const;
    void unpack_pixel(size_t index, const uint32_t* in);

private:
    int m_width = 0, m_height = 0;
    AovSet m_aovs;
};

}  // namespace voxray
