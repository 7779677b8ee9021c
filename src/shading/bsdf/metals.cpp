// The named metals' RGB complex indices (shading/bsdf/metals.h).
#include "voxray/shading/bsdf/metals.h"

#include <algorithm>

namespace voxray {

namespace {

struct MetalIor {
    const char* name;
    Vec3f eta, k;
    Vec3f nm{650.f, 550.f, 450.f};  // the wavelengths of eta and k's three entries
};

// n and k at 650 / 550 / 450 nm as tabulated for RGB rendering (from the measured optical
// constants of Palik, Johnson & Christy); titanium at 642 / 529 / 464 nm. Iron stands in for
// steel, which has no single measured index; aluminum is the American spelling.
const MetalIor kMetals[] = {
    {"aluminium", {1.3456f, 0.96521f, 0.61722f}, {7.4746f, 6.3995f, 5.3031f}},
    {"aluminum", {1.3456f, 0.96521f, 0.61722f}, {7.4746f, 6.3995f, 5.3031f}},
    {"chromium", {3.1071f, 3.1812f, 2.3230f}, {3.3314f, 3.3291f, 3.1350f}},
    {"copper", {0.27105f, 0.67693f, 1.3164f}, {3.6092f, 2.6248f, 2.2921f}},
    {"gold", {0.18299f, 0.42108f, 1.3734f}, {3.4242f, 2.3459f, 1.7704f}},
    {"iron", {2.9114f, 2.9497f, 2.5845f}, {3.0893f, 2.9318f, 2.7670f}},
    {"platinum", {2.3757f, 2.0847f, 1.8453f}, {4.2655f, 3.7153f, 3.1365f}},
    {"silver", {0.15943f, 0.14512f, 0.13547f}, {3.9291f, 3.1900f, 2.3808f}},
    {"steel", {2.9114f, 2.9497f, 2.5845f}, {3.0893f, 2.9318f, 2.7670f}},
    {"titanium", {2.18385f, 1.8364f, 1.72103f}, {2.9550f, 2.5188f, 2.3034f}, {642.f, 529.f, 464.f}},
};

}  // namespace

bool conductor_ior(const std::string& name, Vec3f& eta, Vec3f& k) {
    for (const MetalIor& m : kMetals) {
        if (name == m.name) {
            eta = m.eta;
            k = m.k;
            return true;
        }
    }
    return false;
}

bool conductor_ior_at(const std::string& name, double nm, float& eta, float& k) {
    for (const MetalIor& m : kMetals) {
        if (name != m.name) continue;
        // The entries run from long to short wavelengths: clamp outside, linear between.
        const float x = float(nm);
        const int i = x >= m.nm[1] ? 0 : 1;
        const float t = std::clamp((m.nm[i] - x) / (m.nm[i] - m.nm[i + 1]), 0.f, 1.f);
        eta = m.eta[i] + t * (m.eta[i + 1] - m.eta[i]);
        k = m.k[i] + t * (m.k[i + 1] - m.k[i]);
        return true;
    }
    return false;
}

const std::vector<std::string>& known_metals() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const MetalIor& m : kMetals) v.emplace_back(m.name);
        std::sort(v.begin(), v.end());
        return v;
    }();
    return names;
}

}  // namespace voxray
