// `voxray compare`: how far a mesh lies from the sub-voxel iso-surface of the volume it was
// reconstructed from (seed 003 §1.1, §2). The steps, each in its own file here:
//   iso-surface   extract_isosurface + IsoField (src/analysis/isosurface): marching cubes with
//                 consistent topology, vertices projected onto the reconstructed field;
//   samples       every vertex plus area-uniform face points, on both surfaces (surface_samples);
//   distances     mesh -> iso and iso -> mesh, signed by the field (deviation);
//   statistics    area-weighted, per direction, Hausdorff (deviation_stats);
//   overlap       the mesh voxelized on the volume's grid against the thresholded volume (overlap);
//   regions       clusters of out-of-tolerance area on the mesh (regions);
//   polarity      which side of the iso value the material lies on, given or detected (polarity);
//   alignment     optional pre-alignment for an unknown pose (global_alignment), then trimmed,
//                 optionally scaled point-to-plane ICP (icp), an --initial-transform
//                 (transform_file), unit/axis hints (space_hints).
// The report (HTML, JSON, CSV, PLY, PNG) is written by compare_report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "voxray/analysis/compare/deviation.h"
#include "voxray/analysis/compare/deviation_stats.h"
#include "voxray/analysis/compare/overlap.h"
#include "voxray/analysis/compare/polarity.h"
#include "voxray/analysis/compare/regions.h"
#include "voxray/analysis/isosurface.h"
#include "voxray/mesh/triangle_mesh.h"
#include "voxray/volume/volume.h"

namespace voxray {

enum class Alignment { none, icp, global };  // global: principal-axes pre-alignment, then ICP

struct CompareOptions {
    std::optional<double> iso;          // nullopt: --iso auto
    double tolerance_mm = 0.1;
    // The verdict: pass when at least this fraction of the area is within +-tolerance in both
    // directions (no-data area counts against it).
    double pass_fraction = 0.95;
    SamplingDesc sampling{};            // trilinear (default) or tricubic B-spline with prefilter
    // Face points per mm^2 on each surface, plus every vertex; 0: one per voxel face (1 / h^2 for
    // the smallest spacing h), the scan's own resolution.
    double samples_per_mm2 = 0.0;
    double search_mm = 0.0;             // 0: 10 voxels
    MaterialSide material = MaterialSide::detect;
    Alignment align = Alignment::none;
    bool icp_scale = false;
    double icp_trim = 1.0;              // trimmed ICP: the fraction of closest pairs each iteration fits
    std::optional<Mat4d> initial_transform;  // the mesh's motion before anything else (--initial-transform)
    bool overlap = true;                // voxelize the mesh on the volume's grid (Dice, Jaccard)
    bool quiet = true;
};

struct CompareResult {
    double iso = 0;
    std::string iso_how;                // "given" or the auto threshold's sentence
    TriangleMesh mesh;                  // as measured (after alignment)
    TriangleMesh iso_surface;
    IsosurfaceStats iso_stats;
    double samples_per_mm2 = 0;         // the density used
    std::vector<SurfaceSample> mesh_samples, iso_samples;
    std::vector<SampleDeviation> mesh_to_iso, iso_to_mesh;
    DeviationStats mesh_stats, iso_stats_dev;
    double hausdorff_mm = 0;            // symmetric: max of the two one-sided
    double bbox_diagonal_mm = 0;        // of the volume's iso-surface: MeshLab's scale for distances
    std::vector<float> vertex_deviation;  // per mesh vertex (mesh -> iso), NaN for no data
    std::optional<VolumeOverlap> overlap;
    std::vector<DeviationRegion> regions;
    bool pass = false;
    std::vector<std::string> notes;     // what the user should know (hints, alignment, no data)
    Polarity polarity;
    // The mesh's motion from as given to as measured: initial transform, pre-alignment, ICP.
    Mat4d alignment{1.0};
    std::string alignment_text;
    struct Registration {
        bool applied = false;           // an ICP or pre-alignment ran
        bool ok = true;                 // false: the fit is no fit (see failure); the verdict is FAIL
        double scale = 1.0, scale_sigma = 0.0;
        double matched_fraction = 1.0;  // of the mesh's area within matched_mm of the scan's surface after the fit
        double matched_mm = 0.0;
        double rms_mm = 0.0;            // point-to-plane residual RMS of the kept pairs
        std::string failure;
    } registration;
    struct Seconds {
        double iso = 0, bvh = 0, sampling = 0, mesh_to_iso = 0, iso_to_mesh = 0, statistics = 0, overlap = 0, regions = 0, align = 0;
    } seconds;
};

// `mesh` is in the volume's world coordinates (mm) already (units and axis convention applied).
CompareResult run_compare(const Volume& volume, const TriangleMesh& mesh, const CompareOptions& options);

}  // namespace voxray
