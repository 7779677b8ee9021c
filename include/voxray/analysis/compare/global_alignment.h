// Pre-alignment for a mesh in an unknown pose (VGSTUDIO MAX's "pre-alignment", CloudCompare's
// and Open3D's global registration before ICP): both surfaces' area-weighted centroids and
// principal axes give the candidate poses -- every proper rotation that maps the mesh's axes onto
// the scan's (the 24 signed permutations with determinant +1, so a shape whose principal extents
// are close, a cube or a cylinder, is covered too) -- with the scale from the principal extents
// when it is unknown. Each candidate is screened by a few ICP iterations on a small subsample and
// scored by the fraction of the mesh it lays within `match_mm` of the scan's surface (then by its
// residual); the best three are refined on a larger one, and the best of those is the starting
// pose of the full ICP.
//
// It needs the two surfaces to be of the same object, with the scan's surface not dominated by
// other things (a support table, a second part): then give --initial-transform instead.
#pragma once

#include <string>
#include <vector>

#include "voxray/surface/mesh_bvh.h"

namespace voxray {

// Area-weighted centroid and principal axes of a point set: axes are unit columns ordered by
// decreasing variance (a right-handed frame), variances the eigenvalues of the covariance (mm^2).
struct PrincipalFrame {
    Vec3d centroid{0.0};
    Mat3d axes{1.0};
    Vec3d variances{0.0};
};
PrincipalFrame principal_frame(const std::vector<Vec3d>& points, const std::vector<double>& weights);

// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: the eigenvectors as
// columns, eigenvalues in decreasing order.
void symmetric_eigen(const Mat3d& m, Mat3d& vectors, Vec3d& values);

struct GlobalAlignmentOptions {
    bool scale = false;         // estimate one uniform scale from the principal extents
    double match_mm = 1.0;      // a source point this close to the target counts as matched
    double search_mm = 50.0;    // the refining ICP's pairing range
    int refine_iterations = 20; // of the best candidates' ICP (screening takes 6)
    size_t max_points = 3000;   // source points the best are refined with (a third screen every candidate)
};

struct AlignmentCandidate {
    Mat4d transform{1.0};       // world_from_source
    double matched_fraction = 0, rms_mm = 0;
};

struct GlobalAlignment {
    Mat4d transform{1.0};       // the best candidate, refined: world_from_source
    double scale = 1.0;         // the principal-extents estimate (1 without options.scale)
    std::vector<AlignmentCandidate> candidates;  // every one tried, in order (as screened, or refined)
    size_t best = 0;
    std::string message;
};

GlobalAlignment align_global(const std::vector<Vec3d>& source, const std::vector<double>& source_weights,
                             const std::vector<Vec3d>& target_points, const std::vector<double>& target_weights,
                             const MeshBvh& target, const GlobalAlignmentOptions& options = {});

}  // namespace voxray
