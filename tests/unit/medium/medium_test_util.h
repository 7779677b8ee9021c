// Media built by the tests from closed-form fields: a scene in mode = "path" around a volume in
// memory, and its VolumeMedium, so the trackers are checked against quadrature of the field.
#pragma once

#include <memory>
#include <vector>

#include "integrator/path/volume_medium.h"
#include "voxray/scene/render_scene.h"

namespace voxray::test_media {

// An f32 volume of n^3 voxels of `spacing` mm centred on the origin, f(world).
template <class F>
Volume field_volume(int n, double spacing, F&& f) {
    GridGeometry g;
    g.dims = Vec3i(n);
    g.spacing = Vec3d(spacing);
    g.origin = Vec3d(-0.5 * (n - 1) * spacing);
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) v.set_value(i, j, k, f(g.world_from_index(Vec3d(i, j, k))));
    v.update_range();
    return v;
}

// A path-mode scene holding `volume` with the physical medium sigma_t = value (per mm, so the
// volume's values are the extinction) unless `medium` says otherwise.
struct MediumRig {
    RenderScene scene;
    std::unique_ptr<VolumeMedium<float>> medium;

    MediumRig(Volume volume, MediumDesc medium_desc = identity_medium(), SamplingDesc sampling = {})
        : MediumRig(std::move(volume), volume_desc(medium_desc, sampling)) {}

    // With a whole [[volume]] description (classifiers, unit distance, ...).
    MediumRig(Volume volume, const VolumeDesc& v) {
        SceneDesc d;
        d.path = "<test>";
        d.render.mode = RayMode::path;
        d.volumes.push_back(v);
        std::vector<Volume> vols;
        vols.push_back(std::move(volume));
        scene = build_scene(d, std::move(vols));
        const VolumeObject& obj = scene.volumes.front();
        medium = std::make_unique<VolumeMedium<float>>(obj, d.volumes.front().medium, obj.material);
    }

    static VolumeDesc volume_desc(const MediumDesc& medium_desc, const SamplingDesc& sampling) {
        VolumeDesc v;
        v.name = "medium";
        v.sampling = sampling;
        v.medium = medium_desc;
        return v;
    }

    static MediumDesc identity_medium() {
        MediumDesc m;
        m.sigma_t = PiecewiseLinear<float>({{0.f, 0.f}, {1000.f, 1000.f}});
        return m;
    }
};

}  // namespace voxray::test_media
