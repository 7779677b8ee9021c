#include "voxray/colour/colour_mode.h"

#include "voxray/colour/colour_spaces.h"

namespace voxray {

const char* colour_mode_name(ColourMode m) {
    switch (m) {
        case ColourMode::xyz: return "xyz";
        case ColourMode::luv: return "luv";
        case ColourMode::spectral: return "spectral";
        case ColourMode::rgb: break;
    }
    return "rgb";
}

const std::vector<std::string>& colour_mode_names() {
    static const std::vector<std::string> names = {"rgb", "xyz", "luv", "spectral"};
    return names;
}

bool parse_colour_mode(const std::string& name, ColourMode& out) {
    if (name == "rgb") return out = ColourMode::rgb, true;
    if (name == "xyz") return out = ColourMode::xyz, true;
    if (name == "luv") return out = ColourMode::luv, true;
    if (name == "spectral") return out = ColourMode::spectral, true;
    return false;
}

namespace {

// Rec.709 -> XYZ divided by the white's XYZ: diag(1 / W) * M, with W = M * (1, 1, 1).
Mat3d normalised_xyz_from_rec709() {
    const Mat3d M = rgb_to_xyz(ColourSpace::linear_rec709);
    const Vec3d W = M * Vec3d(1.0);
    Mat3d scale(1.0);
    for (int i = 0; i < 3; ++i) scale[i][i] = 1.0 / W[i];
    return scale * M;
}

}  // namespace

glm::mat3 film_from_rec709(ColourMode m) {
    return m == ColourMode::xyz ? glm::mat3(normalised_xyz_from_rec709()) : glm::mat3(1.f);
}

glm::mat3 rec709_from_film(ColourMode m) {
    return m == ColourMode::xyz ? glm::mat3(glm::inverse(normalised_xyz_from_rec709())) : glm::mat3(1.f);
}

}  // namespace voxray
