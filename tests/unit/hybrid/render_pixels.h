// Renders a scene given as text (with optional in-memory volumes) and returns its film, for
// tests that check pixels against hand-computed values.
#pragma once

#include <string>
#include <vector>

#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

namespace voxray::test_hybrid {

inline Film render_text(const std::string& text, std::vector<Volume> volumes = {}) {
    SceneDesc d = parse_scene(text, "hybrid.toml");
    RenderScene scene = build_scene(d, std::move(volumes));
    Film film(d.film.width, d.film.height, AovSet{});
    RenderOptions o;
    o.quiet = true;
    render(scene, film, o);
    return film;
}

inline Vec4f pixel(const Film& film, int x, int y) { return film.rgba[film.pixel_index(x, y)]; }

}  // namespace voxray::test_hybrid
