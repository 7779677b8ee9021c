// What a component's surface tells: its area (for the sphericity), and how far a point lies
// from the part's outer surface.
#pragma once

#include <memory>
#include <vector>

#include "voxray/analysis/porosity/phase_labels.h"
#include "voxray/volume/sampling.h"

namespace voxray {

class Volume;

// The area (mm^2) of the component's own iso-surface: marching cubes on a crop of its bounding
// box plus 3 voxels, other components of the phase in the crop filled with a value well out of
// the phase, vertices projected onto `sampling`'s reconstruction (extract_isosurface). The
// polyhedron is inscribed in the surface, so the area is a little low for small pores (2.6 % at
// r = 3 voxels, 0.3 % at r = 8: the sphericity of a sphere reads 1.027 and 1.003).
double component_surface_area(const Volume& volume, const PhaseLabels& labels, uint32_t component, const SamplingDesc& sampling);

// Points on the part's outer surface: the crossings, interpolated linearly along each lattice
// edge, between voxels of the void components open to the outside and voxels out of the void
// phase (material). The nearest one to a query is found through a k-d tree (O(log n) a query,
// however deep in the part the point lies).
class OuterSurface {
public:
    OuterSurface(const Volume& volume, const PhaseLabels& voids);
    size_t points() const { return m_points.size(); }
    // Distance (mm) from `world` to the nearest surface point; +infinity when there is none.
    double distance(const Vec3d& world) const;

private:
    static constexpr size_t kLeaf = 8;
    void build(size_t node, size_t begin, size_t end);
    void nearest(size_t node, size_t begin, size_t end, const Vec3d& q, double& best2) const;

    std::vector<Vec3f> m_points;  // world, in k-d tree order
    std::vector<uint8_t> m_axis;  // split axis per node, heap order (root 1)
};

}  // namespace voxray
