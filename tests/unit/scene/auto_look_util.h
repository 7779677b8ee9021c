// What the automatic-scene tests share: rendering a parsed scene on a 48^2 film, and the image
// assertions -- the air transparent (the corners look past the data through air and see the
// black background), the material opaque and lit (the centre).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

namespace voxray::test {

// `volumes`: already read (the scene's own files otherwise).
inline Film render_48(const SceneDesc& desc, std::vector<Volume> volumes = {}, const VolumeReadOptions& ro = {}) {
    const RenderScene scene = volumes.empty() ? build_scene(desc, ro) : build_scene(desc, std::move(volumes));
    Film film(48, 48, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film;
}

// The film's colour over the black background (its alpha is the background's, 1 everywhere).
inline float brightness(const Film& f, int x, int y) {
    const Vec4f c = f.rgba[f.pixel_index(x, y)];
    return (c.r + c.g + c.b) / 3.f;
}

inline void expect_air_clear_and_core_opaque(const Film& f, const std::string& what) {
    const float corner = std::max({brightness(f, 0, 0), brightness(f, 47, 0), brightness(f, 0, 47), brightness(f, 47, 47)});
    std::printf("%s: corner brightness %.4f, centre %.4f\n", what.c_str(), corner, brightness(f, 24, 24));
    EXPECT_LT(corner, 0.005f) << what << ": the air must stay transparent";
    EXPECT_GT(brightness(f, 24, 24), 0.3f) << what << ": the material must be opaque and lit";
}

}  // namespace voxray::test
