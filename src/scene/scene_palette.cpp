#include "voxray/scene/scene_palette.h"

#include "voxray/scene/render_scene.h"

namespace voxray {

ScenePalette scene_palette(const RenderScene& scene) {
    ScenePalette p;
    p.background = scene.desc.film.background;
    p.lights = scene.lights;
    for (const VolumeObject& v : scene.volumes) {
        p.volume_materials.push_back(v.material);
        p.object_materials.emplace_back();
        p.object_colors.emplace_back();
        if (!v.objects) continue;
        for (const ObjectDesc& o : v.objects->objects) {
            p.object_materials.back().push_back(o.material ? *o.material : v.material);
            p.object_colors.back().push_back(o.color);
        }
    }
    for (const SurfaceObject& o : scene.surfaces.objects()) {
        p.surface_materials.push_back(o.material);
        p.color_by_to_film.push_back(o.color_by.to_film);
    }
    return p;
}

}  // namespace voxray
