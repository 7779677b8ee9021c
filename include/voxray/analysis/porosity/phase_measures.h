// Sub-voxel volume and centroid of every component of a phase (phase_labels.h), from the
// reconstructed field rather than from voxel counts.
//
// The region measured is where the reconstruction (Catmull-Rom by default: interpolating, C1,
// no global prefilter) lies in the phase. One pass over the lattice cells (the cubes between
// eight samples): a cell whose eight corners all belong to one component counts whole; a cell
// with corners in and out of the phase is supersampled on an S^3 lattice (S = 8: 512 points,
// evaluated separably from the cell's 4^3 samples), each point in the phase going to the nearest
// corner in the phase -- so two regions meeting in one cell split it along the corners' Voronoi
// faces. Each cell's lattice is shifted by its own hashed offset (Cranley-Patterson rotation), so
// the count is unbiased even for faces parallel to the grid. Cells with no corner in the phase
// count nothing. The measured region therefore lies in
// the cell box [0, dims - 1], the samples' own box.
//
// Trilinear reconstruction is available, but its iso-surface of a curved boundary is biased
// inward by about h^2 / (6 r) (a sphere of radius r voxels loses 1 / (2 r^2) of its volume: 5.6 %
// at r = 3), which Catmull-Rom does not have (docs/porosity.md).
#pragma once

#include <vector>

#include "voxray/analysis/porosity/phase_labels.h"
#include "voxray/volume/sampling.h"

namespace voxray {

struct ComponentMoments {
    double volume = 0;   // voxel volumes (index space)
    Vec3d moment{0.0};   // integral of the index position over the region
    Vec3d centroid() const { return volume > 0 ? moment / volume : Vec3d(0.0); }
};

struct PhaseMeasureOptions {
    Reconstruction reconstruction = Reconstruction::catmull_rom;  // trilinear or catmull_rom
    int subsamples = 8;                                            // S per axis in a mixed cell
    bool quiet = true;
};

// One entry per component of `labels`; deterministic for any thread count (fixed chunks of z
// slabs, summed in order). Throws voxray::Error for a reconstruction other than the two above.
std::vector<ComponentMoments> measure_components(const Volume& volume, const PhaseLabels& labels,
                                                 const PhaseMeasureOptions& options);

}  // namespace voxray
