// The fields a scene's classifiers read, kept by what they are made of so that a program that
// builds several scenes in one run (voxray sweep, animations, tests) computes each field once.
// A build marks what it uses (begin_build ... get ... end_build); end_build frees every entry
// the build did not keep, so a field no classifier uses any more costs no memory. The scene
// holds shared pointers to the fields it renders with, so freeing an entry never pulls data
// from under a built scene.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "voxray/volume/volume.h"

namespace voxray {

class FieldCache {
public:
    struct Lookup {
        std::shared_ptr<const Volume> volume;
        double seconds = 0.0;  // time to make it in this call; 0 when it came from the cache
        bool cached = false;
    };

    // Starts a build: every entry counts as unused until get() keeps it.
    void begin_build();
    // The field under `key`, made by `make` when the cache has none. `keep`: the built scene
    // renders with it (an intermediate, used only to make another field, passes false and is
    // freed by end_build unless a later get keeps it). An empty key is never cached.
    Lookup get(const std::string& key, bool keep, const std::function<Volume()>& make);
    // Frees the entries this build did not keep. Returns how many bytes that released.
    size_t end_build();

    size_t entry_count() const { return m_entries.size(); }
    size_t size_bytes() const;

private:
    struct Entry {
        std::shared_ptr<const Volume> volume;
        bool kept = false;
    };
    std::map<std::string, Entry> m_entries;
};

}  // namespace voxray
