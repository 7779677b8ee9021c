// Values of command-line options that CLI11 does not parse for us, shared by the subcommands.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/core/math.h"
#include "voxray/volume/sampling.h"

namespace voxray::app {

// "N" or "X,Y,Z" (also "XxYxZ") -> three numbers; `what` names the option in errors.
template <class T> glm::vec<3, T> parse_triple(const std::string& text, const char* what) {
    std::string s = text;
    for (char& c : s)
        if (c == ',' || c == 'x' || c == 'X') c = ' ';
    std::istringstream in(s);
    std::vector<T> v;
    T x;
    while (in >> x) v.push_back(x);
    if (!in.eof() || (v.size() != 1 && v.size() != 3))
        throw Error(std::string(what) + ": expected N or X,Y,Z, got '" + text + "'");
    return v.size() == 1 ? glm::vec<3, T>(v[0]) : glm::vec<3, T>(v[0], v[1], v[2]);
}

// --reconstruction of the surface commands (mesh, compare): the field whose iso-surface they
// extract and measure against. "tricubic" is the interpolating B-spline (prefiltered), so the
// surface passes through the voxels' own crossings.
inline SamplingDesc parse_surface_reconstruction(const std::string& name) {
    SamplingDesc s;
    if (name == "trilinear") return s;
    if (name == "tricubic" || name == "tricubic-bspline") {
        s.reconstruction = Reconstruction::tricubic_bspline;
        s.prefilter = true;
        return s;
    }
    const std::string hint = did_you_mean(name, {"trilinear", "tricubic"});
    throw Error("--reconstruction: unknown '" + name + "' (known: trilinear, tricubic)" + (hint.empty() ? "" : "; " + hint));
}

}  // namespace voxray::app
