// A volume material for Blinn-Phong ray casting: colour and the ambient, diffuse and specular
// coefficients with the shininess exponent (VolCastIA seed 003 §4.4).
#pragma once

#include "voxray/core/math.h"

namespace voxray {

struct Material {
    Vec3f color{0.f};
    float ambient = 0.f;
    float diffuse = 0.f;
    float specular = 0.f;
    float shininess = 1.f;

    // Componentwise affine combination; the linear classifier mixes materials with it.
    static Material mix(const Material& a, const Material& b, float w) {
        return Material{a.color + w * (b.color - a.color), a.ambient + w * (b.ambient - a.ambient),
                        a.diffuse + w * (b.diffuse - a.diffuse), a.specular + w * (b.specular - a.specular),
                        a.shininess + w * (b.shininess - a.shininess)};
    }
};

}  // namespace voxray
