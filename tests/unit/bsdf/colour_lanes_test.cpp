// The BSDFs in four lanes (bsdf_types.h: the colour a path carries, Vec4f for four-wavelength
// spectral paths) compute each lane as the three-lane BSDF does, for every surface model:
//  - eval's f cos in lane k is the one of the three-lane BSDF with that lane's colour (lanes 0-2
//    of colour (a, b, c), lane 3 of (d, d, d)), whatever the fourth colour: f does not depend
//    on the lobe-selection weights, which average the lanes (colours chosen so that no
//    diffuse + specular sum exceeds 1, the one place the lanes are scaled together);
//  - with a grey colour in every lane, eval, sample (direction, lobe, weight) and their pdfs
//    equal the three-lane BSDF's.
// To float rounding: 1e-5 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "voxray/shading/bsdf/surface_bsdf.h"

using namespace voxray;

namespace {

SurfaceMaterial material(SurfaceModel model, float roughness) {
    SurfaceMaterial m;
    m.model = model;
    m.roughness = roughness;
    m.ior = 1.45f;
    m.metallic = 0.3f;
    return m;
}

void expect_lane(float got, float want, const char* what, int lane) {
    EXPECT_NEAR(got, want, 1e-5f * std::max(1.f, std::abs(want))) << what << ", lane " << lane;
}

struct Pair {
    BsdfT<Vec4f> four;
    BsdfT<Vec3f> three, last;
};

// The Vec4f BSDF of (colour, d) and the Vec3f ones of colour and of (d, d, d), for model m.
Pair make_pair(const SurfaceMaterial& m, const Vec3f& colour, float d) {
    const Vec3f eta(0.18f, 0.42f, 1.37f), k(3.4f, 2.4f, 1.8f);  // gold-like
    const float eta_d = 0.9f, k_d = 2.2f;
    return Pair{make_surface_bsdf(m, Vec4f(colour, d), Vec4f(eta, eta_d), Vec4f(k, k_d)), make_surface_bsdf(m, colour, eta, k),
                make_surface_bsdf(m, Vec3f(d), Vec3f(eta_d), Vec3f(k_d))};
}

const Vec3f kDirs[] = {glm::normalize(Vec3f(0.3f, 0.2f, 0.9f)), glm::normalize(Vec3f(-0.5f, 0.1f, 0.6f)),
                       glm::normalize(Vec3f(0.1f, -0.7f, -0.4f))};

std::vector<SurfaceMaterial> every_model() {
    std::vector<SurfaceMaterial> out;
    for (SurfaceModel model : {SurfaceModel::lambertian, SurfaceModel::conductor, SurfaceModel::dielectric, SurfaceModel::plastic,
                               SurfaceModel::blinn_phong, SurfaceModel::pbr})
        for (float roughness : {0.f, 0.5f})
            for (bool named_metal : {false, true}) {
                if (named_metal && model != SurfaceModel::conductor) continue;
                out.push_back(material(model, roughness));
                if (named_metal) out.back().metal = "gold";
            }
    return out;
}

}  // namespace

TEST(BsdfColourLanes, EachLaneIsItsOwnColoursBsdf) {
    int checked = 0;
    for (const SurfaceMaterial& m : every_model()) {
        const Pair p = make_pair(m, Vec3f(0.7f, 0.45f, 0.2f), 0.9f);
        for (const Vec3f& wo : kDirs)
            for (const Vec3f& wi : kDirs) {
                const BsdfEvalT<Vec4f> e4 = p.four.eval(wo, wi);
                const BsdfEval e3 = p.three.eval(wo, wi), el = p.last.eval(wo, wi);
                for (int c = 0; c < 3; ++c) expect_lane(e4.f_cos[c], e3.f_cos[c], "eval", c);
                expect_lane(e4.f_cos[3], el.f_cos[0], "eval", 3);
                checked += e3.f_cos != Vec3f(0.f);
            }
    }
    EXPECT_GT(checked, 30) << "evaluations with some reflection or transmission";
}

TEST(BsdfColourLanes, GreyLanesSampleAsThreeDo) {
    int checked = 0;
    for (const SurfaceMaterial& m : every_model()) {
        const Pair p = make_pair(m, Vec3f(0.55f), 0.55f);
        // A named metal's index differs per lane: grey it too.
        const Pair q = m.metal.empty() ? p
                                       : Pair{make_surface_bsdf(m, Vec4f(0.55f), Vec4f(0.4f), Vec4f(2.f)),
                                              make_surface_bsdf(m, Vec3f(0.55f), Vec3f(0.4f), Vec3f(2.f)),
                                              make_surface_bsdf(m, Vec3f(0.55f), Vec3f(0.4f), Vec3f(2.f))};
        for (const Vec3f& wo : kDirs) {
            for (const Vec3f& wi : kDirs) {
                const BsdfEvalT<Vec4f> e4 = q.four.eval(wo, wi);
                const BsdfEval e3 = q.three.eval(wo, wi);
                expect_lane(e4.pdf, e3.pdf, "pdf", -1);
                for (int c = 0; c < 4; ++c) expect_lane(e4.f_cos[c], e3.f_cos[c % 3], "eval", c);
            }
            for (float u_lobe : {0.1f, 0.6f, 0.95f}) {
                const Vec2f u(0.37f, 0.81f);
                const BsdfSampleT<Vec4f> s4 = q.four.sample(wo, u_lobe, u);
                const BsdfSample s3 = q.three.sample(wo, u_lobe, u);
                ASSERT_EQ(s4.valid(), s3.valid());
                if (!s3.valid()) continue;
                EXPECT_EQ(s4.lobe, s3.lobe);
                for (int c = 0; c < 3; ++c) expect_lane(s4.wi[c], s3.wi[c], "sampled direction", c);
                for (int c = 0; c < 4; ++c) expect_lane(s4.weight[c], s3.weight[c % 3], "weight", c);
                expect_lane(s4.pdf, s3.pdf, "sample pdf", -1);
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 50);
}
