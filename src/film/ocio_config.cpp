#include "ocio_config.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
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

OCIO::ConstCPUProcessorRcPtr display_processor(const std::string& display, const std::string& view) {
    check_display_view(display, view);
    try {
        OCIO::ConstConfigRcPtr config = active_ocio_config();
        auto transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
        transform->setDisplay(display.c_str());
        transform->setView(view.c_str());
        return config->getProcessor(transform)->getDefaultCPUProcessor();
    } catch (const OCIO::Exception& e) {
        throw Error("OCIO display '" + display + "', view '" + view + "': " + e.what());
    }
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
