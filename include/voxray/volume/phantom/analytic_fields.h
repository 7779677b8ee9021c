// The analytic fields behind the phantoms, as functions of a world point (mm), with their exact
// gradients -- the ground truth that reconstruction, gradient and isosurface tests compare
// against (DESIGN "Accuracy is measured, not assumed"). Every field is centred on the origin.
//
// Gradients are of the value itself (pointing from low to high value), in value units per mm.
#pragma once

#include <functional>
#include <span>

#include "voxray/core/math.h"
#include "voxray/volume/phantom/phantom.h"

namespace voxray {

struct FieldSample {
    double value = 0.0;
    Vec3d gradient{0.0};
};

// Partial-volume edge across a surface: Phi(-d/blur), the standard normal CDF, with d the signed
// distance (negative inside). It is what a CT scanner with a Gaussian point-spread function of
// sigma `blur` records across a flat edge. blur = 0 gives a step (0.5 exactly on the surface).
double edge_profile(double signed_distance_mm, double blur_mm);
// d/dd of edge_profile; 0 for blur = 0.
double edge_profile_derivative(double signed_distance_mm, double blur_mm);

// Signed distances (value, mm) with their gradients (unit outward normals; 0 where undefined:
// the sphere's centre, the torus's axis and core circle).
FieldSample sphere_distance(const Vec3d& p, double radius_mm);
// Torus around the z axis: ring of radius major_mm in the z = 0 plane, tube radius minor_mm.
FieldSample torus_distance(const Vec3d& p, double major_mm, double minor_mm);

// background + (material - background) * edge_profile(distance, blur).
struct EdgeParams {
    double blur_mm = 1.0;
    double background = 0.0;
    double material = 1.0;
};
FieldSample sphere_field(const Vec3d& p, double radius_mm, const EdgeParams& edge);
FieldSample torus_field(const Vec3d& p, double major_mm, double minor_mm, const EdgeParams& edge);

// Marschner & Lobb, "An evaluation of reconstruction filters for volume rendering", IEEE
// Visualization 1994, eq. (1)-(2), on u in [-1,1]^3:
//   rho(u)   = (1 - sin(pi u_z / 2) + alpha (1 + rho_r(sqrt(u_x^2 + u_y^2)))) / (2 (1 + alpha))
//   rho_r(r) = cos(2 pi f_M cos(pi r / 2)),   f_M = 6, alpha = 0.25 in the paper.
// rho lies in [0, 1]. World p maps to u = p / half_extent_mm per axis, so the cube fills the
// grid; the value is background + (material - background) * rho.
struct MarschnerLobbParams {
    Vec3d half_extent_mm{1.0};
    double frequency = 6.0;  // f_M
    double alpha = 0.25;
    double background = 0.0;
    double material = 1.0;
};
FieldSample marschner_lobb_field(const Vec3d& p, const MarschnerLobbParams& params);

// One ellipsoid of the 3-D Shepp-Logan head: density added inside
// (x'/a)^2 + (y'/b)^2 + (z'/c)^2 <= 1, with x' = R(phi,theta,psi) (p - centre).
struct SheppLoganEllipsoid {
    double density;             // A
    double a, b, c;             // semi-axes, in [-1,1]^3 units
    double x0, y0, z0;          // centre
    double phi, theta, psi;     // Euler angles, degrees
};
// The 10-ellipsoid table of the 3-D Shepp-Logan head phantom as in M. Schabel's phantom3d
// (MATLAB File Exchange, after Kak & Slaney, "Principles of Computerized Tomographic Imaging",
// 1988, extended to 3-D), with the "modified" contrasts of P. Toft, "The Radon Transform",
// 1996, pp. 199-200 (the default), or the original Shepp-Logan contrasts.
std::span<const SheppLoganEllipsoid> shepp_logan_ellipsoids(bool original_contrast = false);

struct SheppLoganParams {
    Vec3d half_extent_mm{1.0};  // the table's [-1,1]^3 maps onto this box
    bool original_contrast = false;
    double background = 0.0;
    double material = 1.0;
    // Partial-volume edge (mm, Gaussian sigma) of every ellipsoid; 0 keeps the table's sharp,
    // piecewise-constant phantom. Sharp edges sampled on a grid are staircases that shading
    // turns into terraces; a blur of about a voxel makes the phantom look like a CT scan.
    double blur_mm = 0.0;
};
// background + (material - background) * sum of density_i * w_i(p), with w_i the indicator of
// ellipsoid i (blur 0; the gradient is then 0, a distribution on the surfaces) or Phi(-d_i/blur)
// of the first-order signed distance d_i = (rho - 1) / |grad rho| to it, rho being the
// ellipsoid's normalised radius. The gradient of the blurred field is the first-order one,
// sum density_i Phi'(d_i) grad rho / |grad rho|: exact on spheres, approximate elsewhere.
FieldSample shepp_logan_field(const Vec3d& p, const SheppLoganParams& params);

// The field a phantom spec describes, defaults resolved (radii), before noise and quantisation.
std::function<FieldSample(const Vec3d&)> phantom_field(const PhantomSpec& spec);

// The spec with every "0 = automatic" field replaced by the value make_phantom uses.
PhantomSpec resolve_phantom_defaults(const PhantomSpec& spec);

}  // namespace voxray
