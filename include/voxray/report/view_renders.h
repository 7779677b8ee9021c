// The views a report draws of one set of meshes (four sides of a compared part, of a milled
// part, of a wall-thickness map): the scene is built for the first view and aimed
// (aim_camera) at each later one, so a million-triangle mesh gets its BVH built once rather
// than once per view. Each view's image is what a scene built for it alone renders, bit for bit.
#pragma once

#include <optional>
#include <vector>

#include "voxray/film/film.h"
#include "voxray/scene/render_scene.h"

namespace voxray::report {

// The film of a built scene, rendered quietly at the scene's own size and settings.
Film render_film(const RenderScene& scene);

class ViewRenders {
public:
    explicit ViewRenders(std::vector<MeshDesc> meshes) : m_meshes(std::move(meshes)) {}

    // `view` gives the film, camera, render settings and lights (a report's settings text,
    // parsed); the meshes are this object's. A view whose film, render or lights differ from
    // the built scene's gets a scene of its own.
    Film render(SceneDesc view);

private:
    std::vector<MeshDesc> m_meshes;
    std::optional<RenderScene> m_scene;
};

}  // namespace voxray::report
