// Every colour a render reads, gathered in one place: the lights, the background, the white of
// unit light, the volumes' materials and the surfaces' materials and colour-map matrices.
// Integrators take their colours from a palette, never from the scene, so the same built scene
// (volumes, macrocells, BVHs) can be rendered with other colours: the spectral mode renders it
// once per group of three wavelengths, each pass with the palette of those wavelengths in the
// three channels (integrator/spectral_render.h). Everything an integrator does to colour is
// per channel, so a channel may as well hold a wavelength.
#pragma once

#include <vector>

#include "voxray/classify/linear_material.h"
#include "voxray/shading/light.h"
#include "voxray/shading/surface_material.h"

namespace voxray {

struct RenderScene;

struct ScenePalette {
    // The colour unit white light has in the space computed in: (1, 1, 1) for the RGB modes;
    // the unit-luminance D65 spectrum at the pass's wavelengths for spectral passes. What the
    // renderer shows without a light (unshaded samples, projection greys) is a reflectance or
    // a grey times this white.
    Vec3f white{1.f};
    Vec3f background{0.f};
    std::vector<Light> lights;                      // as the scene resolved them (headlights flagged)
    std::vector<LinearMaterial> volume_materials;   // one per RenderScene::volumes entry
    // Two-level rendering: per volume, per object (VolumeObject::objects) its DVR material and
    // the colour of its other local modes; empty for a volume without objects.
    std::vector<std::vector<LinearMaterial>> object_materials;
    std::vector<std::vector<Vec3f>> object_colors;
    std::vector<SurfaceMaterial> surface_materials; // one per SurfaceScene::objects() entry
    std::vector<glm::mat3> color_by_to_film;        // per surface object: Rec.709 -> channels
};

// The colours the scene was built with (in the space its colour mode computes in).
ScenePalette scene_palette(const RenderScene& scene);

}  // namespace voxray
