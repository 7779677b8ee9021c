// libFuzzer target: the scene parser (TOML -> SceneDesc, with a --set override) on arbitrary
// text, and the same text read as a mill scene ([mill], [[tool]]: mill/simulate/mill_job.h). Any voxray::Error is a correct answer; anything else -- a crash, a sanitizer report, an
// exception of another type -- is a finding. Seeds: scenes/*.toml and tests/data/malformed-scenes.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "voxray/mill/simulate/mill_job.h"
#include "voxray/scene/scene_desc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // The first line doubles as an override, so the --set path is fuzzed too.
    const std::string first_line = text.substr(0, std::min(text.find('\n'), size_t(200)));
    for (const auto& overrides : {std::vector<std::string>{}, std::vector<std::string>{first_line}}) {
        try {
            voxray::parse_scene(text, "fuzz.toml", overrides);
        } catch (const voxray::Error&) {
        }
        try {
            voxray::mill::parse_mill_job(text, "fuzz.toml", overrides);
        } catch (const voxray::Error&) {
        }
    }
    return 0;
}
