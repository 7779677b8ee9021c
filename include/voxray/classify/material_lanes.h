// Materials of a batch of samples as structure-of-arrays, the layout the SIMD classification
// (classify/linear_material_batch.h) writes and the SIMD shading (shading/blinn_phong_batch.h)
// reads.
#pragma once

#include "voxray/classify/material.h"

namespace voxray {

struct MaterialLanes {
    static constexpr int kCapacity = 16;

    alignas(64) float red[kCapacity], green[kCapacity], blue[kCapacity];
    alignas(64) float ambient[kCapacity], diffuse[kCapacity], specular[kCapacity], shininess[kCapacity];

    void set(int i, const Material& m) {
        red[i] = m.color.r, green[i] = m.color.g, blue[i] = m.color.b;
        ambient[i] = m.ambient, diffuse[i] = m.diffuse, specular[i] = m.specular, shininess[i] = m.shininess;
    }
    Material get(int i) const {
        return Material{Vec3f(red[i], green[i], blue[i]), ambient[i], diffuse[i], specular[i], shininess[i]};
    }
};

}  // namespace voxray
