// The scene `voxray render` draws with no arguments. It is embedded so a fresh build renders
// without any file beside the binary; scenes/default.toml is the same text for reading.
#include "voxray/scene/scene_desc.h"

namespace voxray {

const std::string& default_scene_text() {
    static const std::string text =
#include "default_scene.inc"
        ;
    return text;
}

}  // namespace voxray
