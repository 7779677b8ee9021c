// Runs a SIMD kernel test once per instruction set the build compiled and this CPU runs, with
// Highway's dispatch mocked to each in turn, then restores the CPU's best. A -march=native build
// compiles one target; the portable build (the sanitizer one) compiles all of them, so there
// each kernel's SSE, AVX2, AVX-512 and one-lane versions are tested, not only the one this CPU
// would pick. `check` may take the target (a HWY_* bit) to state what differs between them.
#pragma once

#include <gtest/gtest.h>

// As in the kernels (volume/simd/trilinear_batch.cpp): without it Highway 1.0.3 stops on
// -march=native.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#include <hwy/targets.h>

#include <cstdint>
#include <type_traits>

namespace voxray::test {

template <class Check>
void for_each_simd_target(Check&& check) {
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        SCOPED_TRACE(hwy::TargetName(target));
        if constexpr (std::is_invocable_v<Check, int64_t>) check(target);
        else check();
    }
    hwy::SetSupportedTargetsForTest(0);  // back to the CPU's best
}

// Whether Highway's MulAdd is one fused operation on `target` (x86: AVX2 and up); on the others
// it is a product and a sum, rounded twice.
inline bool fuses_multiply_add(int64_t target) { return (target & (HWY_AVX2 | HWY_AVX3 | HWY_AVX3_DL)) != 0; }

}  // namespace voxray::test
