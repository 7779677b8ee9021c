// What a render was made from, as named hashes: the scene's tables as parsed (SceneDesc::
// source_tables) and the data the built scene holds (each volume's voxels and geometry, each
// field, each mesh and environment map file). A resumed render compares the stored fingerprint
// with the scene's and names what differs (integrator/progressive/resume_file.cpp).
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/render_scene.h"

namespace voxray {

struct FingerprintEntry {
    std::string what;  // "[camera]", "[[volume]] #1", "data of volume 'ct'", ...
    std::string hash;  // 16 hex digits
    bool operator==(const FingerprintEntry&) const = default;
};
using SceneFingerprint = std::vector<FingerprintEntry>;

SceneFingerprint scene_fingerprint(const RenderScene& scene);

// A JSON object {what: hash}, and back (throws voxray::Error on text that is not one).
std::string fingerprint_json(const SceneFingerprint& f);
SceneFingerprint fingerprint_from_json(const std::string& text);

// Empty when both hold the same entries; else what differs, e.g.
// "[camera] differs; [[light]] #2 is new; [[mesh]] #1 is gone".
std::string fingerprint_differences(const SceneFingerprint& stored, const SceneFingerprint& now);

}  // namespace voxray
