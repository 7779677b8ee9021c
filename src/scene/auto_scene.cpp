#include "voxray/scene/auto_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "voxray/analysis/compare/iso_threshold.h"
#include "voxray/analysis/compare/polarity.h"
#include "voxray/core/error.h"
#include "voxray/volume/io/dicom.h"

namespace voxray {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                      [](char want, char have) { return std::tolower(static_cast<unsigned char>(have)) == want; });
}

// A path as the scene file will read it: relative to the scene's folder when that is shorter.
std::string path_from(const std::string& path, const std::string& scene_dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec);
    if (ec) return path;
    const fs::path base = fs::absolute(scene_dir.empty() ? fs::path(".") : fs::path(scene_dir), ec);
    const fs::path rel = ec ? fs::path() : abs.lexically_normal().lexically_relative(base.lexically_normal());
    // Relative when the file sits at or below the scene's folder; else absolute (no ../../ chains).
    const bool climbs = rel.empty() || *rel.begin() == "..";
    return (climbs ? abs.lexically_normal() : rel).generic_string();
}

// The object's name in the scene: the file's stem, or a folder's own name ("ct/" -> "ct").
std::string display_name(const std::string& path) {
    std::filesystem::path p(path);
    if (!p.has_filename()) p = p.parent_path();
    return p.stem().string();
}

// A TOML basic string.
std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string num(double v) {
    std::ostringstream s;
    s.precision(7);
    s << v;
    std::string t = s.str();
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // TOML: a float, not an integer
    return t;
}

const char* kHeader =
    "# voxray's automatic scene for %s (voxray render FILE / voxray scene FILE).\n"
    "# The camera frames the data (no position given); edit anything below.\n";

std::string header(const std::string& what) {
    char buf[512];
    std::snprintf(buf, sizeof buf, kHeader, what.c_str());
    return buf;
}

// The film, the camera and, path traced, the integrator's settings.
std::string film_and_camera(AutoRender how) {
    std::string s = "[film]\nwidth = 640\nheight = 480\n";
    if (how == AutoRender::path) s += "spp = 64    # enough to judge the look; raise it for a still\n";
    s += "\n[camera]\n"
         "# An oblique view from the front (LPS: -y is anterior), z up.\n"
         "fov = 30\nview_dir = [0.45, 1.0, -0.35]\nup = [0, 0, 1]\n\n";
    if (how == AutoRender::path) s += "[render]\nmode = \"path\"\n\n[render.path]\nmax_depth = 8\n\n";
    return s;
}

const char* kLights =
    "[[light]]\ntype = \"headlight\"\nintensity = 0.8\n\n"
    "[[light]]\ntype = \"ambient\"\nintensity = 0.25\n";

// A key light from the camera's upper left (the camera looks along [0.45, 1, -0.35], z up;
// this direction travels to its right, away and down) for shadows that show the shape, and a
// sky that fills them without being seen.
const char* kPathLights =
    "[[light]]\ntype = \"directional\"\ndirection = [0.65, 0.35, -0.68]\nintensity = 2.0\n\n"
    "[[light]]\ntype = \"ambient\"\nintensity = 0.3\n";

// The classified volume as a medium: a strong gradient (a surface) scatters by a BRDF about
// the gradient (Kroes et al.'s hybrid scattering), elsewhere a slightly forward phase function.
const char* kPathMedium =
    "[volume.medium]\nsurface_scattering = 30\nsurface_roughness = 0.45\nphase = \"henyey-greenstein\"\ng = 0.2\n\n";

}  // namespace

InputKind input_kind(const std::string& path) {
    for (const char* ext : {".stl", ".obj", ".ply", ".3mf", ".stl.gz", ".obj.gz", ".ply.gz", ".3mf.gz"})
        if (ends_with(path, ext)) return InputKind::mesh;
    for (const char* ext : {".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz", ".tif", ".tiff", ".vdb"})
        if (ends_with(path, ext)) return InputKind::volume;
    if (ends_with(path, ".toml")) return InputKind::scene;
    // A folder is a volume (DICOM series or TIFF stack); so is a DICOMDIR, a .dcm or any file with
    // "DICM" at byte 128.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec) || ends_with(path, ".dcm") || is_dicom_path(path)) return InputKind::volume;
    // Another name: a scene if it reads like TOML (a comment, a [table] or key = value first).
    std::ifstream in(path, std::ios::binary);
    std::string line;
    while (in && std::getline(in, line)) {
        const size_t a = line.find_first_not_of(" \t\r");
        if (a == std::string::npos) continue;
        const char c = line[a];
        if (c == '#' || c == '[' || line.find('=') != std::string::npos) return InputKind::scene;
        break;
    }
    throw Error(path + ": neither a scene (.toml) nor a file voxray reads: volumes .nrrd .nhdr .mha .mhd .nii "
                       ".nii.gz .tif .tiff .vdb .dcm or a DICOM folder, meshes .stl .obj .ply .3mf (also .gz)");
}

std::string auto_volume_scene(const std::string& path, const Volume& volume, const std::string& scene_dir, AutoRender integrator) {
    const double lo = volume.min_value(), hi = volume.max_value();
    std::ostringstream s;
    s << header(path);
    s << film_and_camera(integrator);
    s << "[[volume]]\nname = " << quoted(display_name(path)) << "\nfile = " << quoted(path_from(path, scene_dir)) << "\n";
    // What the reader chose, so the scene reads the same data again.
    if (const auto it = volume.metadata.find("SeriesInstanceUID"); it != volume.metadata.end())
        s << "series = " << quoted(it->second) << "    # the DICOM series drawn (voxray info lists the folder's)\n";
    if (const auto it = volume.metadata.find("vdb_grid"); it != volume.metadata.end())
        s << "grid = " << quoted(it->second.substr(0, it->second.find(" ("))) << "    # the OpenVDB grid drawn\n";
    s << "step = 0.5\n\n";
    std::vector<HistogramPeak> peaks;
    std::string how;
    double iso = 0;
    try {
        const IsoThreshold t = auto_iso_threshold(volume);
        peaks = t.peaks;
        iso = t.iso;
        how = t.how;
    } catch (const Error& e) {
        how = e.what();
    }
    std::sort(peaks.begin(), peaks.end(), [](const HistogramPeak& a, const HistogramPeak& b) { return a.value < b.value; });
    const double range = hi - lo, eps = 1e-6 * std::max(range, 1.0);
    // The transfer functions' ends, a little beyond the values (a value outside every point is
    // transparent, and the printed numbers round).
    const double bottom = lo - 1e-4 * std::max(range, 1.0), top = hi + 1e-4 * std::max(range, 1.0);
    s << "# Values " << num(lo) << " .. " << num(hi) << " (as stored). Histogram peaks:";
    for (const HistogramPeak& p : peaks) s << " " << num(p.value) << " (" << num(100 * p.fraction) << " % of the voxels)";
    s << (peaks.empty() ? " none found" : "") << ".\n";
    // A CT: three or more peaks (air, soft tissue, bone), or two with a long dense tail above the
    // upper one -- farther above it than the two peaks lie apart (bone and metal are too few
    // voxels to make a peak of their own).
    const bool tail = peaks.size() == 2 && hi - peaks[1].value > peaks[1].value - peaks[0].value;
    if (peaks.size() >= 3 || tail) {
        // Air, the first material (soft tissue, resin), and the dense one: the densest significant
        // peak, or for a tail a quarter of the air|soft distance above the soft peak.
        const double air = peaks.front().value, soft = peaks[1].value;
        const double b = tail ? soft + 0.25 * (soft - air) : 0.5 * (soft + peaks.back().value);
        const double a = 0.5 * (air + soft), w = 0.1 * (b - a);
        // The faint layer's alpha per unit distance. Path traced, the layer scatters the light
        // it takes (many times: it brightens and veils what lies beneath) where the ray caster
        // only attenuates; a fifth of the ray caster's alpha keeps the dense surface readable.
        const char* faint = integrator == AutoRender::path ? "0.006" : "0.03";
        s << "# " << (tail ? "Two peaks and values far above the upper one" : "Three or more peaks")
          << ": a CT. A faint layer from midway air|soft (" << num(a) << ", peaks " << num(air) << " and " << num(soft)
          << ") of alpha " << faint
          << "\n# and an opaque surface from " << num(b)
          << (tail ? " (a quarter of the air|soft distance above the soft peak: the dense tail)" : " (midway soft|densest peak)")
          << ".\n";
        s << "[volume.opacity]\npoints = [\n  { value = " << num(std::min(bottom, a - w - eps)) << ", alpha = 0.0 },\n  { value = " << num(a - w)
          << ", alpha = 0.0 },\n  { value = " << num(a + w) << ", alpha = " << faint << " },\n  { value = " << num(b - w)
          << ", alpha = " << faint << " },\n  { value = " << num(b + w) << ", alpha = 0.85 },\n  { value = " << num(std::max(top, b + 2 * w))
          << ", alpha = 0.9 },\n]\n\n";
        s << "[volume.material]\npoints = [\n  { value = " << num(std::min(bottom, b - w - eps)) << ", color = [0.85, 0.55, 0.45] },\n  { value = "
          << num(b - w) << ", color = [0.85, 0.55, 0.45] },\n  { value = " << num(b + w)
          << ", color = [0.95, 0.92, 0.85], specular = 0.4, shininess = 30 },\n  { value = " << num(std::max(top, b + 2 * w))
          << ", color = [0.95, 0.92, 0.85], specular = 0.4, shininess = 30 },\n]\n\n";
    } else if (peaks.size() == 2) {
        const double outside = grid_border_median(volume);
        const bool below = std::isfinite(outside) && outside > iso;
        const double w = 0.02 * range;
        s << "# Two peaks: one surface at ISO-50, " << num(iso) << " (" << how << ").\n"
          << "# The grid's border (the outside) has the median value " << num(outside) << ", "
          << (below ? "above it: the material lies below (a signed distance negative inside, a mould)."
                    : "below it: the material lies above.")
          << "\n";
        if (below)
            s << "[volume.opacity]\npoints = [\n  { value = " << num(std::min(bottom, iso - 2 * w)) << ", alpha = 1.0 },\n  { value = " << num(iso - w)
              << ", alpha = 1.0 },\n  { value = " << num(iso + w) << ", alpha = 0.0 },\n  { value = " << num(std::max(top, iso + 2 * w))
              << ", alpha = 0.0 },\n]\n\n";
        else
            s << "[volume.opacity]\npoints = [\n  { value = " << num(std::min(bottom, iso - 2 * w)) << ", alpha = 0.0 },\n  { value = "
              << num(iso - w) << ", alpha = 0.0 },\n  { value = " << num(iso + w) << ", alpha = 1.0 },\n  { value = "
              << num(std::max(top, iso + 2 * w)) << ", alpha = 1.0 },\n]\n\n";
        s << "[volume.material]\npoints = [\n  { value = " << num(bottom) << ", color = [0.9, 0.86, 0.78], specular = 0.3 },\n"
          << "  { value = " << num(std::max(top, lo + 1e-6)) << ", color = [0.9, 0.86, 0.78], specular = 0.3 },\n]\n\n";
    } else {
        s << "# Fewer than two peaks (" << how << "): voxray's default ramp on the value range\n"
          << "# (transparent below 30 % of it, rising to alpha 0.6 at the top).\n\n";
    }
    if (integrator == AutoRender::path) s << kPathMedium;
    s << (integrator == AutoRender::path ? kPathLights : kLights);
    return s.str();
}

std::string auto_mesh_scene(const std::string& path, const std::string& scene_dir, AutoRender integrator) {
    std::ostringstream s;
    s << header(path);
    s << film_and_camera(integrator);
    s << "[[mesh]]\nname = " << quoted(display_name(path)) << "\nfile = "
      << quoted(path_from(path, scene_dir)) << "\nmaterial = { model = \"pbr\", color = [0.75, 0.77, 0.82], roughness = 0.35 }\n\n";
    s << (integrator == AutoRender::path ? kPathLights : kLights);
    return s.str();
}

}  // namespace voxray
