// A 64-bit hash of bytes, for telling whether two things are the same (a scene a resumed render
// continues, data files) -- not for security. Eight bytes at a time through the mixer of
// rng.h (a SplitMix64 finaliser), so a 300 MB volume hashes in a fraction of a second.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "voxray/core/rng.h"

namespace voxray {

class ContentHash {
public:
    ContentHash& add(const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        size_t i = 0;
        for (; i + 8 <= bytes; i += 8) {
            uint64_t w;
            std::memcpy(&w, p + i, 8);
            word(w);
        }
        uint64_t tail = 0;
        std::memcpy(&tail, p + i, bytes - i);
        word(tail ^ (uint64_t(bytes - i) << 56));
        word(uint64_t(bytes));  // "ab" + "c" differs from "a" + "bc"
        return *this;
    }
    ContentHash& add(std::string_view s) { return add(s.data(), s.size()); }
    template <class T> ContentHash& add_value(const T& v) { return add(&v, sizeof v); }
    uint64_t value() const { return mix64(m_state ^ 0x2545f4914f6cdd1dull); }
    // 16 hex digits.
    std::string hex() const {
        static const char* digits = "0123456789abcdef";
        std::string s(16, '0');
        const uint64_t v = value();
        for (int i = 0; i < 16; ++i) s[15 - i] = digits[(v >> (4 * i)) & 15];
        return s;
    }

private:
    void word(uint64_t w) { m_state = mix64(m_state ^ w) + 0x9e3779b97f4a7c15ull; }
    uint64_t m_state = 0x6a09e667f3bcc908ull;
};

}  // namespace voxray
