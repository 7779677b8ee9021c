// Point-to-plane ICP (Chen & Medioni): the rigid motion, optionally with one uniform scale, that
// best lays a mesh's points on a target surface. compare uses it to take out a registration
// offset before measuring, so the deviations it reports are shape, not placement.
#pragma once

#include <string>
#include <vector>

#include "voxray/surface/mesh_bvh.h"

namespace voxray {

struct IcpOptions {
    bool scale = false;           // also fit one uniform scale (about the source centroid)
    int max_iterations = 60;
    double converged_mm = 1e-5;   // stop when the largest point motion of an iteration is below this
    double search_mm = 20.0;      // closest points farther than this are not paired
    double reject_factor = 3.0;   // pairs farther than reject_factor x the median pair distance are dropped (outliers); <= 0: none
    // Trimmed ICP (Chetverikov et al. 2002) for partial overlap: each iteration fits only the
    // closest `trim_fraction` of the paired points (by weight), so a mesh that is part of the
    // scanned object, or a scan with holes, is not pulled towards surfaces it does not share.
    double trim_fraction = 1.0;
    // The scale's bounds (with `scale`): point-to-plane residuals fall to zero as the source
    // shrinks onto a patch of the target, so an unbounded fitted scale can collapse. A fit that
    // ends on a bound has failed (scale_at_bound).
    double scale_min = 0.8, scale_max = 1.25;
    // Residuals closer than about this area are not independent (a scan's noise and its
    // reconstruction's error vary over a voxel or two), so the scale's standard error counts one
    // independent residual per this much weight at most; 0: every point independent.
    double correlation_weight = 0.0;
    // The pair weight fraction within this distance after the fit is `matched_fraction`.
    double matched_mm = 0.0;      // 0: every pair the last iteration kept counts as matched
};

// The fit as world_from_source(p) = scale * R * (p - c) + c + translation, with c the weighted
// centroid of the source points: translation is how far the source's centroid moved, which
// reads better in a report than the matrix's own column (that also holds R's swing about the
// world origin, far from a CT mesh).
struct IcpResult {
    Mat4d transform{1.0};         // apply to the source (mesh) points: world_from_source
    double scale = 1.0;
    Vec3d translation{0.0};
    Vec3d rotation_deg{0.0};      // R as x, y, z Euler angles (euler_rotation below) for the report
    int iterations = 0;           // solves done
    bool converged = false;
    size_t pairs = 0;             // used in the last iteration
    double scale_sigma = 0;       // the scale's standard error from the last normal equations (0 without scale);
                                  // residuals taken as independent per correlation_weight
    bool scale_at_bound = false;  // the fitted scale ended on scale_min or scale_max: no fit
    double matched_fraction = 0;  // source weight whose closest target point is within matched_mm (or kept), after the fit
    double rms_before_mm = 0, rms_after_mm = 0;  // point-to-plane residual RMS over the paired points
    std::string message;          // e.g. why it stopped
};

// Aligns `source` points (e.g. the mesh's vertices and face samples, with weights = area; empty
// weights count every point once) to the `target` surface by minimising sum w ((T p - q) . n_q)^2,
// with q the closest point of target to T p and n_q the normal of q's triangle. Each iteration
// solves the small-angle linearisation and composes the exact rotation of its angle vector, so R
// stays orthonormal. A direction the target does not pin down (rotation about a sphere's centre,
// sliding along a plane) is held still by a tiny regulariser rather than left to round-off; once
// the RMS stops falling the steps are damped (Levenberg-Marquardt), so a fit whose points trade
// triangles at edges (a faceted sphere turned about its centre) still converges.
IcpResult align_icp(const std::vector<Vec3d>& source, const std::vector<double>& weights, const MeshBvh& target,
                    const IcpOptions& options = {});

// R = Rz(z) Ry(y) Rx(x): about the fixed x axis first, then y, then z; angles in degrees.
Mat3d euler_rotation(const Vec3d& angles_deg);
// The inverse of euler_rotation, with y in [-90, 90].
Vec3d euler_angles_deg(const Mat3d& rotation);

}  // namespace voxray
