// Builds a one-volume scene around a test volume and traces single rays through a chosen ray
// mode, so the modes are checked ray by ray against closed forms.
#pragma once

#include <memory>
#include <vector>

#include "voxray/camera/camera.h"
#include "voxray/integrator/integrator.h"
#include "voxray/scene/render_scene.h"

namespace voxray::test_modes {

inline SceneDesc mode_scene(const RenderDesc& render, float step = 0.5f) {
    SceneDesc d;
    d.path = "<test>";
    d.film.width = d.film.height = 8;
    d.camera.projection = Projection::orthographic;
    d.camera.position = Vec3d(0, 0, 100);
    d.camera.look_at = Vec3d(0.0);
    d.camera.up = Vec3d(0, 1, 0);
    d.camera.view_height = 64.0;
    d.camera_auto = false;
    d.render = render;
    VolumeDesc v;
    v.name = "test";
    v.step = step;
    // Opaque from 50 up, white and purely diffuse: used by DVR and the isosurface material.
    v.opacity = LinearOpacity({{0.f, 0.f, 0.f}, {45.f, 0.f, 0.f}, {50.f, 1.f, 0.f}, {100.f, 1.f, 0.f}});
    const Material white{Vec3f(1.f), 0.f, 1.f, 0.f, 1.f};
    v.material = LinearMaterial({{0.f, white, 0.f}, {100.f, white, 0.f}});
    d.volumes.push_back(v);
    Light head;
    head.headlight = true;
    d.lights.push_back(head);
    return d;
}

struct ModeRig {
    RenderScene scene;
    std::unique_ptr<Camera> camera;
    std::unique_ptr<Integrator> integrator;

    ModeRig(const SceneDesc& desc, Volume volume) {
        std::vector<Volume> vols;
        vols.push_back(std::move(volume));
        scene = build_scene(desc, std::move(vols));
        camera = std::make_unique<Camera>(scene.camera, desc.film.width, desc.film.height);
        integrator = make_integrator(scene, *camera);
    }

    PixelSample trace(const Vec3f& origin, const Vec3f& dir) const {
        Rng rng(1, 0, 0);
        SampleCounters c;
        return integrator->trace(Ray{origin, glm::normalize(dir)}, rng, c);
    }
};

}  // namespace voxray::test_modes
