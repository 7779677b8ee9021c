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

const char* working_space_name(ColourSpace s) {
    switch (s) {
        case ColourSpace::acescg: return "acescg";
        case ColourSpace::rec2020: return "rec2020";
        default: return "rec709";
    }
}

const std::vector<std::string>& working_space_names() {
    static const std::vector<std::string> names = {"rec709", "acescg", "rec2020"};
    return names;
}

bool parse_working_space(const std::string& name, ColourSpace& out) {
    if (name == "rec709") return out = ColourSpace::linear_rec709, true;
    if (name == "acescg") return out = ColourSpace::acescg, true;
    if (name == "rec2020") return out = ColourSpace::rec2020, true;
    return false;
}

namespace {

// RGB -> XYZ divided by the white's XYZ: diag(1 / W) * M, with W = M * (1, 1, 1).
Mat3d normalised_xyz_from(ColourSpace space) {
    const Mat3d M = rgb_to_xyz(space);
    const Vec3d W = M * Vec3d(1.0);
    Mat3d scale(1.0);
    for (int i = 0; i < 3; ++i) scale[i][i] = 1.0 / W[i];
    return scale * M;
}

}  // namespace

glm::mat3 film_from_working(ColourMode m, ColourSpace working) {
    return m == ColourMode::xyz ? glm::mat3(normalised_xyz_from(working)) : glm::mat3(1.f);
}

glm::mat3 working_from_film(ColourMode m, ColourSpace working) {
    return m == ColourMode::xyz ? glm::mat3(glm::inverse(normalised_xyz_from(working))) : glm::mat3(1.f);
}

FilmColourTransform film_colour_transform(ColourMode m, ColourSpace working) {
    FilmColourTransform t;
    t.from_working = film_from_working(m, working);
    t.from_rec709 = t.from_working * glm::mat3(conversion_matrix(ColourSpace::linear_rec709, working));
    return t;
}

}  // namespace voxray
