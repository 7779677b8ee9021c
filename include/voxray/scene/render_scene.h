// A scene built for rendering: volumes loaded, classifiers placed, macrocells computed, camera
// framed. build_scene() builds only what the SceneDesc uses: no gradient volume (gradients are
// computed on the fly), no Embree device for a mesh-free scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "voxray/camera/camera.h"
#include "voxray/scene/scene_desc.h"
#include "voxray/surface/surface_scene.h"
#include "voxray/volume/fields/field_cache.h"
#include "voxray/volume/macrocell_grid.h"
#include "voxray/volume/occupied_samples.h"
#include "voxray/integrator/medium_grids.h"
#include "voxray/shading/lights/make_path_lights.h"

namespace voxray {

// A field a classifier reads (multifield classification, seed 004): f32 on its own grid,
// registered with the drawn volume by world coordinates (integrator/field_probe.h samples it).
struct SceneField {
    std::string name;
    std::shared_ptr<const Volume> volume;
    SamplingDesc sampling;
    std::shared_ptr<const SamplingData> sampling_data;
    float outside = 0.f;                 // the value at points outside its grid
    float gradient_normalisation = 0.f;  // 1 / largest |grad| (world units), when a classifier needs it
    float zero_gradient = 0.f;           // |grad| below which a sample shaded by it is unshaded
};

// What --stats reports per field: how it was made, what it holds, what it cost.
struct FieldStat {
    std::string name;
    std::string what;      // "file ct2.nrrd", "gradient_magnitude of ct", ...
    Vec3i dims{0};
    size_t bytes = 0;
    double seconds = 0.0;  // loading or computing it in this build; 0 when cached
    // "loaded" | "computed" | "cached" (from an earlier build of this process) | "freed" (an
    // intermediate: used to make another field, then released)
    std::string state;
};

// One volume with everything the ray caster needs about it.
struct VolumeObject {
    std::string name;
    Volume volume;
    OpacityClassifier opacity;
    LinearMaterial material;
    SamplingDesc sampling;
    std::shared_ptr<const SamplingData> sampling_data;  // what prepare_sampling precomputed
    MacrocellGrid macrocells;
    std::vector<uint8_t> occupied;  // per macrocell: any opacity under this classification?
    // The DVR marcher's second level of empty-space skipping: kFineCellSize cells and their
    // occupancy. Built for DVR on the volume's own values; empty otherwise (one level).
    MacrocellGrid fine_cells;
    std::vector<uint8_t> fine_occupied;
    // The DVR marcher's scan of sample points against the finest occupancy (kScanCellSize cells
    // where the fine level is built, macrocells otherwise) with its leaps
    // (volume/occupied_samples.h). Built for DVR from the classification, `occupied` and
    // `fine_occupied` (occupied_samples_of): rebuild it when they change. Empty: the marcher
    // walks the cells instead.
    OccupiedSamples occupied_samples;
    float step_voxels = 0.5f;
    // The length (mm) over which a classifier's alpha is the opacity (opacity_unit_distance;
    // the smallest spacing by default). A ray-caster step of dt mm sees 1 - (1 - alpha)^(dt/l),
    // the path tracer's extinction is -ln(1 - alpha) / l.
    float opacity_unit_mm = 1.f;
    // dt / opacity_unit_mm: the exponent of the ray caster's opacity correction.
    float opacity_step_ratio() const { return step_voxels * float(volume.geometry().min_spacing()) / opacity_unit_mm; }
    bool jitter = false;
    bool shading = true;
    float termination = 0.99f;
    std::vector<ClipPlane> clip_planes;
    float zero_gradient = 0.f;      // |grad f| (world units) below which a sample is unshaded
    // 1 / the largest voxel gradient magnitude (world units): classifiers see |grad f| scaled
    // into [0, 1] (seed 003 §4.1). Computed only when the classifier needs the gradient.
    float gradient_normalisation = 0.f;
    uint32_t object_id = 1;
    // Two-level rendering: the volume's objects (null when it has none).
    std::shared_ptr<const ObjectSet> objects;
    // Multifield classification: the RenderScene::fields entry the opacity classifier and the
    // material read; -1: this volume's own values.
    int opacity_field = -1;
    int material_field = -1;
    // The path tracer's medium (majorants, pre-classified sigma_t); built for mode = "path" only.
    std::shared_ptr<const MediumGrids> medium;
};

// The cells of the DVR scan when the volume has a fine level. Half a fine cell: on the cranium CT
// the 2-voxel cells leave 28 % fewer points to reconstruct than 4-voxel ones (13.6 against 18.9
// per ray, 61 % of them visible against 44 %) for 8 % off a frame; single voxels gain 2 % more for
// 8 times the memory (a byte per voxel) and the build.
inline constexpr int kScanCellSize = 2;

// The DVR marcher's scan grid of a volume (VolumeObject::occupied_samples): with a fine level,
// kScanCellSize cells classified from the volume, each occupied only where its fine cell and
// macrocell are too (so edits to those still count); its macrocells when it has no fine level.
OccupiedSamples occupied_samples_of(const VolumeObject& obj);

struct BuildStats {
    double load_seconds = 0.0;   // reading or generating volumes
    double build_seconds = 0.0;  // macrocells, classification, camera
    size_t volume_bytes = 0;
    size_t acceleration_bytes = 0;
    size_t object_bytes = 0;     // two-level rendering: object ids and distance fields
    size_t field_bytes = 0;      // multifield: the fields the scene renders with
    size_t medium_bytes = 0;     // path tracer: majorant grids and pre-classified sigma_t
    size_t environment_bytes = 0;  // path tracer: environment maps and their sampling distributions
    std::vector<FieldStat> fields;
};

struct RenderScene {
    SceneDesc desc;
    CameraDesc camera;  // resolved (auto framing applied)
    std::vector<VolumeObject> volumes;
    std::vector<SceneField> fields;  // the [[field]]s classifiers use (only those)
    std::vector<Light> lights;  // resolved defaults; headlights still flagged
    // The environment maps the lights read, loaded once by build_scene (path mode).
    std::shared_ptr<EnvironmentMapCache> environment_maps;
    SurfaceScene surfaces;      // meshes and CSG solids; empty (no Embree) for a mesh-free scene
    std::vector<std::string> warnings;  // what loaded but is suspect (e.g. an open mesh)
    Bounds3f bounds;            // world bounds of everything renderable
    BuildStats stats;
};

// `cache` (optional) keeps the scene's fields for later builds of this process (voxray sweep
// renders many variations of one scene); without one every field is made afresh.
RenderScene build_scene(const SceneDesc& desc, const VolumeReadOptions& read_options = {}, FieldCache* cache = nullptr);
// The same with the volumes already in memory (one per desc.volumes entry, in order), for
// tests and for analysis commands that render what they computed. Fields derived from an
// in-memory volume are not cached (the scene text does not say what it holds).
RenderScene build_scene(const SceneDesc& desc, std::vector<Volume> volumes, FieldCache* cache = nullptr,
                        const VolumeReadOptions& read_options = {});

// Points a built scene's camera as `view` says (its [camera], framed on the scene's bounds
// when it gives no position), so one scene -- its BVHs, macrocells, classification -- renders
// from several views: the compare report's four views of a million-triangle mesh built its BVH
// four times. The film size, lights and render settings stay the scene's (headlights follow
// the camera: integrators resolve them when they are made).
void aim_camera(RenderScene& scene, const SceneDesc& view);

// The documented default classification for a volume whose scene gives none, placed on its
// value range [lo, hi]: transparent below 30% of the range, rising to alpha 0.6 at the top;
// a neutral bone-white material.
LinearOpacity default_opacity(double lo, double hi);
LinearMaterial default_material(double lo, double hi);

}  // namespace voxray
