// CIE 1976 L*a*b* and L*u*v* (CIE 15:2004) and the CIEDE2000 colour difference. Both
// spaces are relative to a reference white given as XYZ, which every call states: there is no
// default, because a Lab value means nothing without it (for D65 at Y = 1, xy_to_xyz(kWhiteD65)).
#pragma once

#include "voxray/core/math.h"

namespace voxray {

struct Lab {
    double L = 0.0, a = 0.0, b = 0.0;
};

struct Luv {
    double L = 0.0, u = 0.0, v = 0.0;
};

Lab xyz_to_lab(const Vec3d& xyz, const Vec3d& white_xyz);
Vec3d lab_to_xyz(const Lab& lab, const Vec3d& white_xyz);

// XYZ = 0 maps to L*u*v* = 0, where u'v' is undefined.
Luv xyz_to_luv(const Vec3d& xyz, const Vec3d& white_xyz);
Vec3d luv_to_xyz(const Luv& luv, const Vec3d& white_xyz);

// CIEDE2000 (CIE 142-2001), with the parametric factors kL = kC = kH = 1, written after Sharma, Wu
// and Dalal (2005), "The CIEDE2000 Color-Difference Formula: Implementation Notes, Supplementary
// Test Data, and Mathematical Observations", Color Res. Appl. 30(1), 21-30. Symmetric.
double delta_e_2000(const Lab& first, const Lab& second);

}  // namespace voxray
