// LinearMaterial for many values at once with SIMD (Highway dispatches to the CPU's widest
// instruction set), for the visible samples of a ray caster's batch. A lane finds its segment
// by counting the control points at or below its value, then reads both ends' materials (by
// select among up to four points, by gather beyond), so the cost does not branch on the value.
//
// The arithmetic is LinearMaterial's (the segment's transition t = f_i + p (f_i+1 - f_i), the
// weight (f - t) / (f_i+1 - t), Material::mix), so the results agree with it to float rounding:
// tests/unit/classify/linear_material_batch_test.cpp. Materials interpolated in L*u*v* are not
// supported (supported() is false): their colour needs the scalar conversion.
#pragma once

#include <vector>

#include "voxray/classify/linear_material.h"
#include "voxray/classify/material_lanes.h"

namespace voxray {

class LinearMaterialBatch {
public:
    static constexpr int kCapacity = MaterialLanes::kCapacity;

    LinearMaterialBatch() = default;
    explicit LinearMaterialBatch(const LinearMaterial& material);

    bool supported() const { return m_count > 0; }

    // out[i] = material(f[i]) for i < n <= kCapacity. Entries past n up to kCapacity may be read;
    // their outputs are meaningless.
    void operator()(const float* f, int n, MaterialLanes& out) const;

    // The control points as arrays (one entry per point; a segment's entries at its first point).
    struct Points {
        std::vector<float> value, transition, span;  // f_i; t_i; f_i+1 - t_i (1 at the last point)
        std::vector<float> red, green, blue, ambient, diffuse, specular, shininess;
    };

private:
    Points m_points;
    int m_count = 0;
};

}  // namespace voxray
