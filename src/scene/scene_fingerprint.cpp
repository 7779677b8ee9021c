// The scene fingerprint (scene_fingerprint.h). Data is hashed as built -- the voxels a volume
// holds after its filters, not the file that held them -- except meshes and environment maps,
// whose files are hashed (what Embree and the light hold is derived from them alone).
#include "voxray/scene/scene_fingerprint.h"

#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "voxray/colour/spectral_sampling.h"
#include "voxray/core/content_hash.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

void add_volume(ContentHash& h, const Volume& v) {
    const GridGeometry& g = v.geometry();
    h.add_value(g.dims).add_value(g.spacing).add_value(g.origin).add_value(g.direction).add_value(v.type());
    const auto bytes = v.bytes();
    h.add(bytes.data(), bytes.size());
}

std::string file_hash(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "unreadable";
    ContentHash h;
    std::vector<char> buf(size_t(1) << 20);
    while (in) {
        in.read(buf.data(), std::streamsize(buf.size()));
        h.add(buf.data(), size_t(in.gcount()));
    }
    return h.hex();
}

}  // namespace

SceneFingerprint scene_fingerprint(const RenderScene& scene) {
    SceneFingerprint f;
    for (const auto& [what, text] : scene.desc.source_tables) f.push_back({what, ContentHash().add(text).hex()});
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        ContentHash h;
        add_volume(h, scene.volumes[i].volume);
        f.push_back({"data of [[volume]] #" + std::to_string(i + 1), h.hex()});
    }
    for (const SceneField& field : scene.fields) {
        ContentHash h;
        if (field.volume) add_volume(h, *field.volume);
        f.push_back({"data of field '" + field.name + "'", h.hex()});
    }
    for (size_t i = 0; i < scene.desc.meshes.size(); ++i)
        if (!scene.desc.meshes[i].file.empty())
            f.push_back({"file of [[mesh]] #" + std::to_string(i + 1), file_hash(scene.desc.meshes[i].file)});
    for (size_t i = 0; i < scene.desc.lights.size(); ++i)
        if (!scene.desc.lights[i].file.empty())
            f.push_back({"map of [[light]] #" + std::to_string(i + 1), file_hash(scene.desc.lights[i].file)});
    // Hero paths' wavelength plan is the code's, not the scene's: a state written by a voxray
    // whose paths carried other wavelengths must not be continued with these samples.
    if (scene.desc.render.mode == RayMode::path && scene.desc.film.colour == ColourMode::spectral) {
        const std::string plan = "hero paths of " + std::to_string(kPathWavelengths) + " wavelengths, offsets in blocks of " +
                                 std::to_string(kHeroBlock);
        f.push_back({"the spectral path plan (" + plan + ")", ContentHash().add(plan).hex()});
    }
    return f;
}

std::string fingerprint_json(const SceneFingerprint& f) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const FingerprintEntry& e : f) j[e.what] = e.hash;
    return j.dump();
}

SceneFingerprint fingerprint_from_json(const std::string& text) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object()) throw Error("the scene fingerprint is not a JSON object");
    SceneFingerprint f;
    for (const auto& [what, hash] : j.items()) {
        if (!hash.is_string()) throw Error("the scene fingerprint's entry '" + what + "' is not a string");
        f.push_back({what, hash.get<std::string>()});
    }
    return f;
}

std::string fingerprint_differences(const SceneFingerprint& stored, const SceneFingerprint& now) {
    std::map<std::string, std::string> before, after;
    for (const FingerprintEntry& e : stored) before[e.what] = e.hash;
    for (const FingerprintEntry& e : now) after[e.what] = e.hash;
    std::string out;
    auto say = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
    for (const FingerprintEntry& e : now) {
        auto it = before.find(e.what);
        if (it == before.end()) say(e.what + " is new");
        else if (it->second != e.hash) say(e.what + " differs");
    }
    for (const FingerprintEntry& e : stored)
        if (!after.count(e.what)) say(e.what + " is gone");
    return out;
}

}  // namespace voxray
