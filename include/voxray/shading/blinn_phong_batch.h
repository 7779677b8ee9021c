// shade_blinn_phong for many samples at once with SIMD (Highway dispatches to the CPU's widest
// instruction set), for the visible samples of a ray caster's batch (integrator/dvr_marcher.h).
// The samples are laid out as structure-of-arrays; each light is one pass over them, its
// branches (backfacing, unlit, no specular) turned into lane masks.
//
// The arithmetic is shade_blinn_phong's, in the same order, so the colours agree with it to
// float rounding (fused multiply-adds and the vector square root round differently by an ulp):
// tests/unit/render_core/blinn_phong_batch_test.cpp. The specular power is by squaring, as
// specular_power, when every sample has the same whole shininess up to 128; otherwise each
// lane asks specular_power.
#pragma once

#include "voxray/classify/material_lanes.h"
#include "voxray/shading/blinn_phong.h"

namespace voxray {

struct BlinnPhongBatch {
    static constexpr int kCapacity = MaterialLanes::kCapacity;  // samples per call
    static constexpr int kMaxLights = 16; // lights per call (ShadingContext::light_count)

    // Per sample: the world gradient, the world position (read for point lights only), the
    // material, and the transmittance to each light when `has_visibility` (shadows).
    alignas(64) float gx[kCapacity], gy[kCapacity], gz[kCapacity];
    alignas(64) float px[kCapacity], py[kCapacity], pz[kCapacity];
    MaterialLanes material;
    alignas(64) float visibility[kMaxLights][kCapacity];
    bool has_visibility = false;

    // The shaded colours.
    alignas(64) float out_red[kCapacity], out_green[kCapacity], out_blue[kCapacity];

    Vec3f color(int i) const { return Vec3f(out_red[i], out_green[i], out_blue[i]); }
};

// out_*[i] = shade_blinn_phong(material i, gradient i, zero_gradient, position i, ctx) for
// i < n <= kCapacity, with ctx.visibility ignored (the batch's own visibility is read instead).
// Requires ctx.light_count <= kMaxLights. Entries past n up to kCapacity may be read; their
// outputs are meaningless.
void shade_blinn_phong_batch(BlinnPhongBatch& batch, int n, float zero_gradient, const ShadingContext& ctx);

}  // namespace voxray
