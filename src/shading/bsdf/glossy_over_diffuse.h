// Sampling shared by the BSDFs made of a GGX reflection lobe over a diffuse base (plastic,
// diffuse + specular): the lobe is picked with probability p_s, the direction drawn from it, and
// the weight taken as the whole f over the whole mixture pdf (a one-sample mixture). What the
// two differ in -- the specular probability, the smooth lobe's reflectance, eval -- is passed in.
#pragma once

#include <cmath>

#include "voxray/core/sampling.h"
#include "voxray/shading/bsdf/bsdf_types.h"
#include "voxray/shading/bsdf/microfacet.h"

namespace voxray {

// `o` is wo turned to the upper hemisphere; `below` says whether it was turned, and the sampled
// direction is turned back with it. eval(o, i) returns the BSDF's BsdfEval for the turned pair.
template <class C, class Eval>
BsdfSampleT<C> sample_glossy_over_diffuse(const Vec3f& o, bool below, float u_lobe, Vec2f u, float p_s,
                                          const C& smooth_reflectance, const GgxDistribution& distrib, Eval&& eval) {
    BsdfSampleT<C> s;
    if (u_lobe < p_s && distrib.effectively_smooth()) {
        s.wi = reflect_z(o);
        s.weight = smooth_reflectance / p_s;
        s.pdf = p_s;
        s.lobe = BsdfLobe::reflection | BsdfLobe::specular;
    } else {
        Vec3f i;
        if (u_lobe < p_s) {
            const Vec3f m = distrib.sample_visible(o, u);
            if (!(glm::dot(o, m) > 0.f)) return {};
            i = reflect(o, m);
            s.lobe = BsdfLobe::reflection | BsdfLobe::glossy;
        } else {
            i = sample_cosine_hemisphere(u);
            s.lobe = BsdfLobe::reflection | BsdfLobe::diffuse;
        }
        if (!(i.z > 0.f)) return {};
        const BsdfEvalT<C> e = eval(o, i);
        if (!(e.pdf > 0.f) || std::isinf(e.pdf)) return {};
        s.wi = i;
        s.weight = e.f_cos / e.pdf;
        s.pdf = e.pdf;
    }
    if (below) s.wi = flip_z(s.wi);
    return s;
}

}  // namespace voxray
