// The space the renderer computes colour in (film.colour, issue 6; seed 003 §4.12):
//   rgb  scene-linear Rec.709, as the scene file writes its colours;
//   xyz  CIE XYZ, normalised by the white's XYZ (X/Xw, Y/Yw, Z/Zw, D65), so that the white a
//        scene calls (1, 1, 1) stays (1, 1, 1): material colours, their interpolation, shading
//        and compositing all happen in XYZ, and the film is taken back to Rec.709 at the end;
//   luv  transfer-function colours interpolated between their control points in CIE L*u*v*
//        (D65), then shaded and composited in scene-linear Rec.709 (LinearMaterial);
//   spectral  materials, lights and background as spectra (RGB colours lifted to smooth
//        spectra), rendered at sampled wavelengths three at a time and integrated against the
//        CIE 1931 observer to XYZ, then to the film (integrator/spectral_render.h). The scene
//        keeps its Rec.709 colours; the passes evaluate the spectra.
// Everything the renderer does to colours is linear except material x light products; with
// white lights (the default) the two modes therefore agree to float precision (a test pins it),
// and with coloured lights xyz applies the light von Kries-style in XYZ instead of in RGB.
#pragma once

#include <string>
#include <vector>

#include "voxray/colour/colour_spaces.h"
#include "voxray/core/math.h"

namespace voxray {

enum class ColourMode { rgb, xyz, luv, spectral };
const char* colour_mode_name(ColourMode m);
bool parse_colour_mode(const std::string& name, ColourMode& out);
const std::vector<std::string>& colour_mode_names();

// The scene's RGB working space (film.working_space): the space its RGB colours are written in,
// the RGB modes compute in, and the film holds. "rec709" (linear Rec.709, the default),
// "acescg" (ACES AP1, ACES white), "rec2020".
const char* working_space_name(ColourSpace s);
bool parse_working_space(const std::string& name, ColourSpace& out);
const std::vector<std::string>& working_space_names();

// Working-space RGB -> the space the mode composites in, and back: XYZ normalised by the working
// white's XYZ for xyz, identity for rgb, luv and spectral (whose passes convert on their own).
glm::mat3 film_from_working(ColourMode m, ColourSpace working);
glm::mat3 working_from_film(ColourMode m, ColourSpace working);

// How a scene's colours reach the space the renderer computes in. RGB colours are in the working
// space; colours the scene gave as spectra, and colour maps, come as linear Rec.709 (D65).
struct FilmColourTransform {
    glm::mat3 from_working{1.f}, from_rec709{1.f};
    Vec3f operator()(const Vec3f& rgb, bool is_rec709) const { return (is_rec709 ? from_rec709 : from_working) * rgb; }
};
FilmColourTransform film_colour_transform(ColourMode m, ColourSpace working);

}  // namespace voxray
