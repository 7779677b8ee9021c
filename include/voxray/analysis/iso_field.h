// A volume's reconstructed scalar field in world coordinates (mm) with an iso value: the
// surface value == iso that iso-surface extraction meshes and `voxray compare` measures a mesh
// against. Material is where value > iso (CT: bone is bright), so the outward normal of the
// surface is -gradient. A field whose material lies below the iso value (a signed distance that
// is negative inside, an inverted scan, a mould) is read negated with `material_below`: value()
// and gradient() then return -f and -grad f, and iso() returns -iso, so "value > iso is material"
// holds for every user of the field alike.
//
// The voxel type is dispatched once, at construction (a small virtual reconstructor over
// Sampler<T>); every query then converts world -> index through the grid's geometry, so
// direction matrices and anisotropic spacing are handled in one place (GridGeometry).
#pragma once

#include <memory>
#include <optional>

#include "voxray/core/math.h"
#include "voxray/volume/grid_geometry.h"
#include "voxray/volume/sampling.h"

namespace voxray {

class Volume;

class IsoField {
public:
    // Keeps a reference to `volume` (it must outlive the field) and prepares what the sampling
    // needs (prepare_sampling: B-spline coefficients for tricubic-bspline with prefilter). The
    // gradient is always the analytic derivative of the chosen reconstruction, whatever
    // sampling.gradient says, so Newton steps converge on the reconstructed surface itself.
    IsoField(const Volume& volume, const SamplingDesc& sampling, float iso, bool material_below = false);
    ~IsoField();
    IsoField(IsoField&&) noexcept;
    IsoField& operator=(IsoField&&) noexcept;

    float iso() const { return m_iso; }  // in the field's own sign (negated with material_below)
    bool material_below() const { return m_sign < 0; }
    const GridGeometry& geometry() const { return m_geometry; }
    // The |value - iso| that counts as on the surface: 1e-5 of the volume's value range.
    double tolerance() const { return m_tolerance; }

    // Within the grid's sample box: index coordinates in [0, dims-1] on every axis.
    bool inside_grid(const Vec3d& world) const;
    // The reconstructed value; points outside the sample box are clamped to its faces.
    float value(const Vec3d& world) const;
    // d value / d world (value per mm): the filter's analytic derivative mapped by the inverse
    // transpose of the grid's index -> world matrix.
    Vec3d gradient(const Vec3d& world) const;

    // Newton steps along the gradient from `world` onto value == iso. nullopt when `world` or a
    // step lies outside the grid, the point moves farther than max_move_mm from where it started,
    // the gradient vanishes, or |value - iso| <= tolerance() is not reached within max_steps.
    std::optional<Vec3d> project(const Vec3d& world, double max_move_mm, int max_steps = 8) const;

    // The crossing of value == iso on the line p + s * dir closest to p (smallest |s|), with
    // |s| <= max_s: samples outward from s = 0 in both directions at half-voxel steps, then
    // refines the first sign change by bisection-safeguarded secant steps. It does not rely on
    // the gradient at p, so it finds the surface behind or ahead alike. nullopt when the field
    // does not cross iso on the part of the segment inside the grid.
    std::optional<double> crossing_along(const Vec3d& p, const Vec3d& dir, double max_s) const;

    // The reconstruction interface the voxel type is erased behind (index coordinates).
    struct Reconstructor;

private:
    std::unique_ptr<const Reconstructor> m_reconstructor;
    GridGeometry m_geometry;
    Mat3d m_index_from_world;  // inverse of the linear part of world_from_index
    float m_iso;
    float m_sign = 1.f;  // -1: material below the iso value, the field read negated
    double m_tolerance;
};

}  // namespace voxray
