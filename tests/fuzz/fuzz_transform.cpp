// libFuzzer target: the alignment-file reader of `voxray compare --initial-transform` (plain 4x4
// text and ITK/Slicer transform files) on arbitrary bytes, then the file text of what it read
// read back. Any voxray::Error is a correct answer; anything else -- a crash, a sanitizer report,
// an exception of another type, a matrix that is not finite or does not read back -- is a
// finding. Seeds: tests/data/malformed-transforms.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "voxray/analysis/compare/transform_file.h"
#include "voxray/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const voxray::Mat4d m = voxray::parse_transform_text(text, "fuzz.txt");
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(m[c][r])) std::abort();
        // A plain matrix reads back exactly; an ITK one as near as its inversion allows.
        const voxray::Mat4d back = voxray::parse_transform_text(voxray::transform_file_text(m, false), "back.txt");
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (back[c][r] != m[c][r]) std::abort();
    } catch (const voxray::Error&) {
    }
    return 0;
}
