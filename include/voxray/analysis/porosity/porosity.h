// `voxray porosity`: voids and inclusions of a CT of a printed or cast part (VGSTUDIO's
// porosity / inclusion analysis). The steps, each in its own file here:
//   labels     the voids (value <= iso) and, optionally, the inclusions (value > a second
//              threshold) as 6-connected components; voids touching the grid's faces are the
//              outside, not pores (phase_labels);
//   measures   sub-voxel volume and centroid of every component from the reconstructed field
//              (phase_measures);
//   surfaces   each kept component's own iso-surface area (sphericity) and the distance of its
//              centroid to the part's outer surface (pore_surface).
// The part is everything in the samples' box that is not outside: material plus enclosed voids;
// the porosity is the kept pores' volume over it. The report is written by porosity_report.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "voxray/analysis/porosity/phase_labels.h"
#include "voxray/core/math.h"
#include "voxray/volume/sampling.h"
#include "voxray/volume/volume.h"

namespace voxray {

struct PorosityOptions {
    std::optional<double> iso;                  // nullopt: auto (ISO-50 between histogram peaks)
    std::optional<double> inclusion_threshold;  // stored units; none: no inclusion analysis
    // The minimum size of a counted pore or inclusion, on its sub-voxel volume: min_volume_mm3
    // when given, else min_voxels voxel volumes. 8 voxels (an equivalent diameter of 2.5 voxels)
    // by default: smaller regions cannot be told from noise (docs/porosity.md).
    std::optional<double> min_volume_mm3;
    double min_voxels = 8.0;
    Reconstruction reconstruction = Reconstruction::catmull_rom;  // or trilinear
    int subsamples = 8;
    std::optional<double> max_porosity;  // the verdict's limit (fraction); none: no verdict
    bool quiet = true;
};

// One void or inclusion.
struct PoreMeasure {
    int id = 0;                    // 1 = the largest
    double volume_mm3 = 0;
    uint64_t voxels = 0;           // voxels in the phase (raw samples)
    double equivalent_diameter_mm = 0;  // (6 V / pi)^(1/3)
    double surface_area_mm2 = 0;   // its own iso-surface
    double sphericity = 0;         // pi^(1/3) (6 V)^(2/3) / A: 1 for a sphere
    Vec3d centroid{0.0};           // world, mm
    Vec3d centroid_index{0.0};     // index space (voxels)
    double distance_to_surface_mm = 0;  // centroid to the part's outer surface
    Vec3i lo{0}, hi{0};            // index bounding box of its voxels
    uint32_t component = 0;        // in its phase's labels
};

struct PorosityResult {
    double iso = 0;                // stored units
    std::string iso_how;
    std::optional<double> inclusion_threshold;
    std::string reconstruction;
    double voxel_volume_mm3 = 0;
    double min_volume_mm3 = 0;     // the minimum size used
    double grid_volume_mm3 = 0;    // the samples' box
    double outside_volume_mm3 = 0; // void open to the grid's faces
    double part_volume_mm3 = 0;    // grid - outside: material plus enclosed voids
    double material_volume_mm3 = 0;  // part - all enclosed voids (also those under the minimum)
    std::vector<PoreMeasure> pores, inclusions;  // largest first
    double pore_volume_mm3 = 0;    // of the counted pores
    double porosity = 0;           // pore_volume / part_volume
    size_t small_voids = 0;        // enclosed voids under the minimum size
    double small_void_volume_mm3 = 0;
    size_t small_inclusions = 0;
    size_t open_voids = 0;         // void components touching the grid's faces (the outside among them)
    size_t open_inclusions = 0;    // inclusion components touching the grid's faces: not counted
    double inclusion_volume_mm3 = 0;
    double outer_surface_points = 0;
    std::optional<bool> pass;      // with max_porosity
    std::vector<std::string> notes;
    // The components, for the report's render (runs, not a label volume).
    std::shared_ptr<const PhaseLabels> void_labels, inclusion_labels;
    struct Seconds {
        double iso = 0, labels = 0, measures = 0, surfaces = 0, total = 0;
    } seconds;
};

// Throws voxray::Error on bad options, a volume with no void/material contrast (constant), or
// no part (everything outside).
PorosityResult run_porosity(const Volume& volume, const PorosityOptions& options);

}  // namespace voxray
