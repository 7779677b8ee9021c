// libFuzzer target: environment maps on arbitrary bytes, read as .exr, .hdr and .png --
// OpenImageIO decodes the image, voxray checks its header (size cap, 2:1), its values (NaN,
// Inf, negative, all black) and builds the importance distribution. Only voxray::Error is an
// accepted outcome. Seeds: tests/fuzz/make_seeds.py (small valid and broken maps).
#include "fuzz_util.h"
#include "voxray/shading/lights/environment_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    for (const char* name : {"sky.exr", "sky.hdr", "sky.png"}) {
        const std::string path = voxray::fuzz::scratch_path(name);
        voxray::fuzz::write_scratch(path, data, size);
        try {
            const auto map = voxray::load_environment_map(path, voxray::SourceLoc{"fuzz.toml", 1, 1});
            if (map) (void)map->mean_radiance();
        } catch (const voxray::Error&) {
        }
    }
    return 0;
}
