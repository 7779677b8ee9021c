// Every reconstruction filter the sampler offers, for the tests that must hold for all of them
// (macrocell bounds, majorants).
#pragma once

#include <vector>

#include "voxray/volume/sampling.h"

namespace voxray::test_filters {

struct FilterCase {
    const char* name;
    SamplingDesc desc;
};

inline std::vector<FilterCase> every_reconstruction_filter() {
    SamplingDesc nearest, trilinear, bspline, prefiltered, catmull;
    nearest.reconstruction = Reconstruction::nearest;
    bspline.reconstruction = Reconstruction::tricubic_bspline;
    prefiltered.reconstruction = Reconstruction::tricubic_bspline;
    prefiltered.prefilter = true;
    catmull.reconstruction = Reconstruction::catmull_rom;
    return {{"nearest", nearest}, {"trilinear", trilinear}, {"tricubic-bspline", bspline},
            {"tricubic-bspline+prefilter", prefiltered}, {"catmull-rom", catmull}};
}

}  // namespace voxray::test_filters
