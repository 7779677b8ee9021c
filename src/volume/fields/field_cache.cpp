// The field cache: see voxray/volume/fields/field_cache.h.
#include "voxray/volume/fields/field_cache.h"

#include <chrono>

namespace voxray {

void FieldCache::begin_build() {
    for (auto& [key, e] : m_entries) e.kept = false;
}

FieldCache::Lookup FieldCache::get(const std::string& key, bool keep, const std::function<Volume()>& make) {
    Lookup out;
    if (!key.empty())
        if (auto it = m_entries.find(key); it != m_entries.end()) {
            it->second.kept = it->second.kept || keep;
            out.volume = it->second.volume;
            out.cached = true;
            return out;
        }
    const auto t0 = std::chrono::steady_clock::now();
    out.volume = std::make_shared<const Volume>(make());
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!key.empty()) m_entries[key] = Entry{out.volume, keep};
    return out;
}

size_t FieldCache::end_build() {
    size_t freed = 0;
    for (auto it = m_entries.begin(); it != m_entries.end();) {
        if (it->second.kept) {
            ++it;
            continue;
        }
        freed += it->second.volume->size_bytes();
        it = m_entries.erase(it);
    }
    return freed;
}

size_t FieldCache::size_bytes() const {
    size_t n = 0;
    for (const auto& [key, e] : m_entries) n += e.volume->size_bytes();
    return n;
}

}  // namespace voxray
