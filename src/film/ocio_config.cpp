#include "ocio_config.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <sstream>
#include <string_view>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/film/image_output.h"

namespace voxray::film_detail {

extern const std::string_view kEmbeddedOcioConfig;  // ocio_embedded_config.cpp (generated)

namespace {

std::string env_ocio() {
    const char* env = std::getenv("OCIO");
    return env ? std::string(env) : std::string();
}

OCIO::ConstConfigRcPtr load_config(const std::string& env_path) {
    try {
        if (!env_path.empty()) return OCIO::Config::CreateFromFile(env_path.c_str());
        std::istringstream in{std::string(kEmbeddedOcioConfig)};
        return OCIO::Config::CreateFromStream(in);
    } catch (const OCIO::Exception& e) {
        if (!env_path.empty()) throw Error("$OCIO=" + env_path + ": " + e.what());
        // The embedded config is validated by a unit test; reaching this is a build problem.
        throw Error(std::string("voxray's built-in OCIO config does not load: ") + e.what());
    }
}

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
    return s;
}

std::string with_hint(std::string message, const std::string& unknown, const std::vector<std::string>& known) {
    std::string hint = did_you_mean(unknown, known);
    return hint.empty() ? message : message + "; " + hint;
}

}  // namespace

OCIO::ConstConfigRcPtr active_ocio_config() {
    // Keyed by the $OCIO value so that a test (or a long-lived host) that changes $OCIO gets
    // the new config, while a render does not re-parse it per image.
    static std::mutex mutex;
    static std::map<std::string, OCIO::ConstConfigRcPtr> cache;
    const std::string env = env_ocio();
    std::lock_guard lock(mutex);
    auto it = cache.find(env);
    if (it != cache.end()) return it->second;
    OCIO::ConstConfigRcPtr config = load_config(env);
    cache.emplace(env, config);
    return config;
}

const char* ocio_colourspace_name(ColourSpace space) {
    switch (space) {
        case ColourSpace::linear_rec709: return "Linear Rec.709 (sRGB)";
        case ColourSpace::acescg: return "ACEScg";
        case ColourSpace::rec2020: return "Linear Rec.2020";
        case ColourSpace::cie_xyz_d65: return "CIE XYZ-D65";
    }
    throw std::logic_error("ocio_colourspace_name: unknown ColourSpace");
}

std::string input_colourspace(ColourSpace space) {
    OCIO::ConstConfigRcPtr config = active_ocio_config();
    const char* name = ocio_colourspace_name(space);
    // getColorSpace resolves names, aliases and roles alike.
    if (OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(name)) return cs->getName();
    if (space == ColourSpace::linear_rec709)
        if (OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(OCIO::ROLE_SCENE_LINEAR)) return cs->getName();
    // No did-you-mean: the nearest name ("ACES2065-1" for "ACEScg") is often another space.
    std::string message = "the film is in " + std::string(name) + " but the OCIO config (" +
                          active_ocio_config_source() + ") has no colour space named '" + name + "'";
    message += space == ColourSpace::linear_rec709 ? " and no scene_linear role"
                                                   : " (only a Rec.709 film falls back to the scene_linear role)";
    message += "; add '" + std::string(name) + "' (or an alias of that name) to the config, or unset $OCIO for "
               "voxray's built-in config";
    throw Error(message);
}

OCIO::ConstCPUProcessorRcPtr display_processor(ColourSpace input, const std::string& display,
                                               const std::string& view) {
    check_display_view(display, view);
    const std::string src = input_colourspace(input);
    try {
        OCIO::ConstConfigRcPtr config = active_ocio_config();
        auto transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(src.c_str());
        transform->setDisplay(display.c_str());
        transform->setView(view.c_str());
        return config->getProcessor(transform)->getDefaultCPUProcessor();
    } catch (const OCIO::Exception& e) {
        throw Error("OCIO display '" + display + "', view '" + view + "': " + e.what());
    }
}

bool view_is_data(const std::string& display, const std::string& view) {
    OCIO::ConstConfigRcPtr config = active_ocio_config();
    const char* name = config->getDisplayViewColorSpaceName(display.c_str(), view.c_str());
    OCIO::ConstColorSpaceRcPtr cs = name ? config->getColorSpace(name) : nullptr;
    return cs && cs->isData();
}

}  // namespace voxray::film_detail

namespace voxray {

using film_detail::active_ocio_config;

std::vector<std::string> list_displays() {
    auto config = active_ocio_config();
    std::vector<std::string> out;
    for (int i = 0; i < config->getNumDisplays(); ++i) out.emplace_back(config->getDisplay(i));
    return out;
}

std::vector<std::string> list_views(const std::string& display) {
    auto config = active_ocio_config();
    std::vector<std::string> out;
    for (int i = 0; i < config->getNumViews(display.c_str()); ++i)
        out.emplace_back(config->getView(display.c_str(), i));
    return out;
}

void check_display_view(const std::string& display, const std::string& view) {
    const std::vector<std::string> displays = list_displays();
    if (std::find(displays.begin(), displays.end(), display) == displays.end())
        throw Error(film_detail::with_hint("unknown OCIO display '" + display + "' (" +
                                               active_ocio_config_source() + " config has " +
                                               film_detail::join(displays) + ")",
                                           display, displays));
    const std::vector<std::string> views = list_views(display);
    if (std::find(views.begin(), views.end(), view) == views.end())
        throw Error(film_detail::with_hint("unknown OCIO view '" + view + "' for display '" + display +
                                               "' (it has " + film_detail::join(views) + ")",
                                           view, views));
}

std::string_view builtin_ocio_config() { return film_detail::kEmbeddedOcioConfig; }

std::string active_ocio_config_source() {
    std::string env = film_detail::env_ocio();
    return env.empty() ? std::string("built-in") : "$OCIO=" + env;
}

}  // namespace voxray
