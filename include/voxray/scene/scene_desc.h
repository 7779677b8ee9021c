// What a scene file says, parsed and validated, with defaults filled in; nothing built yet.
// docs/scene-format.md documents every key; scene/parse_scene.cpp is the only reader.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "voxray/camera/camera.h"
#include "voxray/classify/linear_material.h"
#include "voxray/classify/medium.h"
#include "voxray/classify/object_map.h"
#include "voxray/classify/opacity_classifier.h"
#include "voxray/csg/csg_tree.h"
#include "voxray/core/error.h"
#include "voxray/integrator/render_desc.h"
#include "voxray/shading/light.h"
#include "voxray/shading/surface_material.h"
#include "voxray/volume/io/read_volume.h"
#include "voxray/volume/phantom/phantom.h"
#include "voxray/volume/filters/filter_desc.h"
#include "voxray/volume/fields/derive_field.h"
#include "voxray/volume/sampling.h"
#include "voxray/voxelize/voxelize.h"
#include "voxray/colour/colour_mode.h"
#include "voxray/colour/spectral_sampling.h"
#include "voxray/shading/colormap.h"
#include "voxray/mesh/triangle_mesh.h"
#include "voxray/post/post_step.h"

namespace voxray {

class Spectrum;

struct FilmDesc {
    int width = 640;
    int height = 480;
    int spp = 1;               // samples per pixel (stratified sub-pixel jitter when > 1)
    uint64_t seed = 1;
    Vec3f background{0.f};     // scene-linear RGB behind everything
    bool transparent = false;  // keep alpha instead of compositing over the background
    ColourMode colour = ColourMode::rgb;  // the space colour is computed in (colour/colour_mode.h)
    // The RGB space of the scene's colours and of the film: working_space = "rec709" | "acescg"
    // | "rec2020" (colour/colour_mode.h).
    ColourSpace working_space = ColourSpace::linear_rec709;
    SpectralSamplingDesc spectral;        // [film.spectral]: wavelengths of the spectral mode
    // The background as a spectrum when the scene gives one (unit luminance x scale);
    // `background` is then its Rec.709 colour.
    std::shared_ptr<const Spectrum> background_spectrum;
};

// A clipping plane: the half-space on the side `normal` points to is cut away.
struct ClipPlane {
    Vec3f point{0.f};
    Vec3f normal{0.f, 0.f, 1.f};  // unit length after parsing
};  // more ray-processing modes come with the stage catalogue

// A volume made by voxelizing one of the scene's [[csg]] solids or [[mesh]]es by name
// ([volume.voxelize], seed 003 §3.1), e.g. to compare a solid with its own voxel model.
struct VoxelizeSource {
    std::string object;  // the name of a [[csg]] or [[mesh]]
    SourceLoc loc;
    VoxelizeOptions options;
};

struct VolumeDesc {
    std::string name;
    SourceLoc loc;                       // where the [[volume]] table starts
    std::string file;                    // resolved against the scene file's folder
    std::optional<RawLayout> raw;        // for raw files
    std::string dicom_series;            // DICOM folders: `series` (UID or number; docs/dicom.md)
    bool dicom_resample = false;         // DICOM: resample irregular stacks (`dicom_resample`)
    std::string grid;                    // OpenVDB files: the grid to read (empty: the default choice)
    std::optional<PhantomSpec> phantom;  // instead of a file
    std::optional<VoxelizeSource> voxelize;  // instead of a file
    Vec3d translate{0.0};                // moves the volume in the world (added to its origin)
    SamplingDesc sampling;               // reconstruction filter and gradient estimator
    std::vector<FilterDesc> filters;     // manipulation stage, applied in order on load
    float step = 0.5f;                   // voxels (of the smallest spacing)
    // The length (mm) a classifier's alpha is the opacity of (VTK's scalar opacity unit
    // distance); absent: the volume's smallest spacing, i.e. one voxel.
    std::optional<float> opacity_unit_distance;
    bool jitter = false;                 // randomise each ray's first sample within one step
    bool shading = true;
    float termination = 0.99f;           // early ray termination at this accumulated opacity
    std::vector<ClipPlane> clip_planes;  // cut-aways of this volume
    // Absent: the documented defaults, placed on the volume's value range when it is loaded.
    std::optional<OpacityClassifier> opacity;
    std::optional<LinearMaterial> material;
    // [volume.medium]: what the path tracer sees (classify/medium.h); defaults derive it from
    // the opacity and material classification.
    MediumDesc medium;
    // Two-level rendering ([[volume.object]], seed 001): the objects, and the label volume they
    // are picked from (`labels`, resolved path; or given in memory) -- absent: threshold ranges.
    std::vector<ObjectDesc> objects;
    std::string labels;
    std::shared_ptr<const Volume> label_volume;
    // Multifield classification (seed 004): the [[field]] whose value the opacity classifier
    // reads (`[volume.opacity] field = ...`) and the one the material reads; empty: this
    // volume's own values. The locations are of those keys, for messages.
    std::string opacity_field, material_field;
    SourceLoc opacity_field_loc, material_field_loc;
    // What the volume's data depends on (file, raw layout, phantom, filters, translate), as
    // text: the cache key of fields derived from it. Empty: not cacheable (voxelized).
    std::string data_key;
};

// A named scalar field the classifiers may read ([[field]], seed 004): loaded from a file or
// a phantom on its own grid (registered with the drawn volume by world coordinates), or derived
// from the drawn volume or another field (volume/fields/derive_field.h). Held as f32.
struct FieldDesc {
    std::string name;
    SourceLoc loc;
    VolumeDesc source;                    // loaded: file/raw/phantom/translate/filters; sampling
    std::optional<DeriveOp> derive;       // derived: the operator, and the name it applies to
    std::string from;
    SourceLoc from_loc;
    DeriveParams params;
    // The value read at points outside the field's grid; absent: the field's minimum.
    std::optional<double> outside;
};


// A triangle mesh in the scene ([[mesh]]): file, units and placement, how it looks.
struct MeshDesc {
    std::string name;
    SourceLoc loc;
    std::string file;                 // resolved against the scene file's folder
    double mm_per_unit = 1.0;         // units = "mm" | "cm" | "m" | "in"
    Mat4d world_from_object{1.0};     // after the unit scale
    SurfaceMaterial material;
    std::shared_ptr<const Spectrum> color_spectrum;  // material.color as a reflectance spectrum, if given so
    bool clip = true;                 // scene [[clip]]s that apply to surfaces cut this mesh
    // Colour by a per-vertex scalar ([mesh.color_by]) instead of material.color: a PLY vertex
    // property of the file, or `vertex_scalar` below.
    std::optional<ColorByDesc> color_by;
    // Programs that build scenes in memory (compare, mill) give the mesh and its scalar here
    // instead of a file; `file` then only names it in messages.
    std::shared_ptr<const TriangleMesh> mesh;
    std::shared_ptr<const std::vector<float>> vertex_scalar;
};

// A CSG solid ([[csg]]): a tree of primitives and closed meshes (csg/csg_tree.h).
struct CsgDesc {
    std::string name;
    SourceLoc loc;
    CsgNode tree;
    std::vector<std::string> mesh_files;  // the tree's mesh operands, resolved paths
    SurfaceMaterial material;
    std::shared_ptr<const Spectrum> color_spectrum;  // material.color as a reflectance spectrum, if given so
    bool clip = true;
};

// A scene-wide cut-away ([[clip]]): a plane (the side `normal` points to is cut away) or a box
// (its inside is cut away, or with keep = "inside" everything outside it). Volumes are always
// cut; surfaces when `surfaces = true`. Shadow rays are cut too: what is clipped casts nothing.
enum class ClipShape { plane, box };
struct ClipDesc {
    SourceLoc loc;
    ClipShape shape = ClipShape::plane;
    Vec3f point{0.f}, normal{0.f, 0.f, 1.f};  // plane
    Bounds3f box;                             // box
    bool keep_inside = false;                 // box: keep the inside instead of cutting it away
    bool volumes = true;
    bool surfaces = false;
};

struct SceneDesc {
    std::string path;  // the scene file, or "<default scene>"
    FilmDesc film;
    CameraDesc camera;
    bool camera_auto = true;  // position/look_at not given: frame the scene's bounds
    Vec3d auto_view_dir{-0.6, -1.0, -0.45};  // from the eye towards the scene, for auto framing
    RenderDesc render;
    std::vector<VolumeDesc> volumes;
    std::vector<FieldDesc> fields;  // [[field]]: named fields for multifield classification
    std::vector<Light> lights;  // empty: one headlight plus a little ambient
    std::vector<MeshDesc> meshes;
    std::vector<CsgDesc> solids;
    std::vector<ClipDesc> clips;
    std::vector<PostStep> post;  // [[post]]: image steps on the rendered film (post/apply_post.h)
    // The scene's TOML as parsed (after --set), one entry per top-level table or array element
    // ("[camera]", "[[volume]] #2"): what a resumed render compares, to say what changed
    // (scene/scene_fingerprint.h). Leaves out what may change between the runs of one render:
    // film.spp (a budget) and [[post]] (applied to the result).
    std::vector<std::pair<std::string, std::string>> source_tables;
    bool has_surfaces() const { return !meshes.empty() || !solids.empty(); }
};

// Parses TOML text. `path` names it in messages and anchors relative file paths.
// `overrides` are "key.path=value" strings applied before validation (--set).
SceneDesc parse_scene(const std::string& text, const std::string& path,
                      const std::vector<std::string>& overrides = {});
SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

// The scene `voxray render` draws without arguments; it is embedded in the binary.
const std::string& default_scene_text();

}  // namespace voxray
