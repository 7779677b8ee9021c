// Unit and axis-convention hints from two bounding boxes: cheap enough to run before every compare,
// and the commonest reasons a CT mesh lands centimetres (or a whole body) away from its volume.
#include "voxray/analysis/compare/space_hints.h"

#include <algorithm>
#include <cstdio>

namespace voxray {

namespace {

constexpr double kSizeTolerance = 1.2;   // sizes "agree", or match a unit ratio, within this factor
constexpr double kGoodOverlap = 0.5;     // IoU above this: the boxes agree
constexpr double kMirrorGain = 0.2;      // a mirror must raise the IoU by at least this to be named
constexpr double kInside = 0.9;          // this share of the mesh's box inside the volume's: "inside"

struct Box {
    Vec3d lo, hi;
    Vec3d center() const { return 0.5 * (lo + hi); }
    double diagonal() const { return glm::length(hi - lo); }
};

Box to_box(const Bounds3f& b) { return {Vec3d(b.lo), Vec3d(b.hi)}; }

double volume_of(const Box& b) {
    const Vec3d e = glm::max(b.hi - b.lo, Vec3d(0.0));
    return e.x * e.y * e.z;
}

struct Overlap {
    double iou = 0;     // intersection over union
    double inside = 0;  // the share of the first box inside the second
};

// Both boxes are grown by 1% of the larger diagonal first, so a flat mesh (a plate, one face of a
// phantom) still has a volume to compare.
Overlap overlap_of(Box a, Box b) {
    const double pad = 0.01 * std::max(a.diagonal(), b.diagonal());
    for (Box* box : {&a, &b}) {
        box->lo -= pad;
        box->hi += pad;
    }
    const double both = volume_of({glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)});
    const double either = volume_of(a) + volume_of(b) - both;
    return {either > 0.0 ? both / either : 0.0, both / volume_of(a)};
}

double iou(const Box& a, const Box& b) { return overlap_of(a, b).iou; }

Box scaled(const Box& b, double s) { return {b.lo * s, b.hi * s}; }

// p' = -p on the axes in `axes` (1 = mirrored), the box's corners swapping sides.
Box mirrored(const Box& b, const Vec3d& axes) {
    Box out = b;
    for (int a = 0; a < 3; ++a)
        if (axes[a] != 0.0) {
            out.lo[a] = -b.hi[a];
            out.hi[a] = -b.lo[a];
        }
    return out;
}

struct Unit {
    double mm;         // millimetres per unit
    const char* flag;  // the --mesh-units value
    const char* name;
};
constexpr Unit kUnits[] = {{10.0, "cm", "centimetres"}, {25.4, "in", "inches"}, {1000.0, "m", "metres"}};

bool near_ratio(double ratio, double target) { return ratio > target / kSizeTolerance && ratio < target * kSizeTolerance; }

template <class... Args> std::string format(const char* fmt, Args... args) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, fmt, args...);
    return buffer;
}

double percent(double fraction) { return 100.0 * fraction; }

// "25.3x", "1012x": a tenth where it still means something.
std::string times(double ratio) { return format(ratio < 100.0 ? "%.1fx" : "%.0fx", ratio); }

}  // namespace

std::vector<SpaceHint> space_hints(const Bounds3f& mesh_bounds, const Bounds3f& volume_bounds) {
    std::vector<SpaceHint> hints;
    if (mesh_bounds.empty() || volume_bounds.empty()) return hints;
    const Box volume = to_box(volume_bounds);
    Box mesh = to_box(mesh_bounds);
    if (!(mesh.diagonal() > 0.0) || !(volume.diagonal() > 0.0)) return hints;

    const double ratio = volume.diagonal() / mesh.diagonal();  // > 1: the mesh is smaller
    const bool sizes_agree = near_ratio(ratio, 1.0);
    const Overlap now = overlap_of(mesh, volume);
    const double overlap = now.iou;
    if (overlap > kGoodOverlap && sizes_agree) return hints;

    // Units first: a mirror only shows once the mesh has its true size.
    double unit_mm = 1.0;
    for (const Unit& unit : kUnits) {
        const Box fixed = scaled(mesh, unit.mm);
        // A mesh inside the volume's box that scaling would not place better is a part of the
        // object (one bone of the scan), not a mesh in other units.
        const bool a_part = now.inside > kInside && iou(fixed, volume) <= overlap;
        if (near_ratio(ratio, unit.mm) && !a_part) {
            unit_mm = unit.mm;
            hints.push_back({format("the mesh's bounding box is %s smaller than the volume's; if the mesh is in %s, add "
                                    "--mesh-units %s (the boxes' overlap, IoU, goes from %.0f%% to %.0f%% scaled by %g)",
                                    times(ratio).c_str(), unit.name, unit.flag, percent(overlap),
                                    percent(iou(fixed, volume)), unit.mm),
                             std::string("--mesh-units ") + unit.flag});
            mesh = fixed;
        } else if (near_ratio(1.0 / ratio, unit.mm)) {
            hints.push_back({format("the mesh's bounding box is %s larger than the volume's; the volume's spacing may be "
                                    "in %s rather than millimetres (check the file's units, or a raw volume's --spacing); "
                                    "no --mesh-units value shrinks a mesh",
                                    times(1.0 / ratio).c_str(), unit.name),
                             ""});
        }
    }

    const double before = iou(mesh, volume);
    if (before > kGoodOverlap) return hints;
    struct Mirror {
        Vec3d axes;
        const char* what;
        const char* flag;
    };
    // Through the world origin only: a mirror about the volume's centre maps the volume's box onto
    // itself, so it cannot change the overlap, and the boxes cannot tell it.
    const Mirror mirrors[] = {
        {{1, 1, 0}, "x and y negated: the mesh looks like RAS coordinates (3D Slicer, NIfTI/ITK-SNAP) against the "
                    "volume's LPS (DICOM); add --mesh-space ras", "--mesh-space ras"},
        {{0, 1, 0}, "y negated, as InVesalius writes its meshes; add --mesh-scale 1,-1,1", "--mesh-scale 1,-1,1"},
    };
    const Mirror* best = nullptr;
    double best_overlap = 0;
    for (const Mirror& m : mirrors) {
        const double o = iou(mirrored(mesh, m.axes), volume);
        if (o > best_overlap) {  // strictly: on a tie the earlier wins
            best = &m;
            best_overlap = o;
        }
    }
    if (best && best_overlap > kGoodOverlap && best_overlap > before + kMirrorGain) {
        hints.push_back({format("the boxes overlap by %.0f%% (IoU), but by %.0f%% with the mesh's %s", percent(before),
                                percent(best_overlap), best->what),
                         best->flag});
    } else if (near_ratio(ratio / unit_mm, 1.0)) {
        const Vec3d offset = mesh.center() - volume.center();
        hints.push_back({format("the boxes have the same size but overlap by %.0f%% only: the mesh's centre is "
                                "(%.1f, %.1f, %.1f) mm from the volume's; the mesh may be in another frame (voxel "
                                "indices, a shifted origin), which no mirror explains",
                                percent(before), offset.x, offset.y, offset.z),
                         ""});
    }
    return hints;
}

std::vector<SpaceHint> mesh_size_hints(const Bounds3f& b) {
    std::vector<SpaceHint> hints;
    if (b.empty()) return hints;
    const double diagonal = glm::length(Vec3d(b.extent()));
    if (diagonal > 0 && diagonal < 2.0)
        hints.push_back({format("the mesh is %.3g mm across: if the part is not that small, the file is probably in metres "
                                "(%.3g mm across in mm); compare takes --mesh-units m",
                                diagonal, 1000 * diagonal),
                         "--mesh-units m"});
    else if (diagonal > 20000.0)
        hints.push_back({format("the mesh is %.3g m across: if the part is not that large, the file is in smaller units "
                                "than mm (micrometres?); compare takes --mesh-scale 0.001",
                                diagonal / 1000),
                         "--mesh-scale 0.001"});
    return hints;
}

}  // namespace voxray
