// libFuzzer target: the G-code reader on arbitrary text, strict and with skip_unsupported, then
// every arc through arc_chord_count and arc_points. Any voxray::Error is a correct answer;
// anything else -- a crash, a sanitizer report, an exception of another type, a move that is
// not finite -- is a finding. Seeds: tests/fuzz/make_seeds.py (fuzz_gcode) and
// tests/data/malformed-gcode.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "voxray/core/error.h"
#include "voxray/mill/gcode/gcode.h"

namespace {

bool finite(const voxray::Vec3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

void check(const voxray::mill::GcodeProgram& program) {
    using namespace voxray::mill;
    for (const Move& m : program.moves) {
        if (!finite(m.from) || !finite(m.to) || !finite(m.centre) || !std::isfinite(m.sweep)) std::abort();
        if (m.kind != MoveKind::arc_cw && m.kind != MoveKind::arc_ccw) continue;
        try {
            arc_chord_count(m, 1e-4);  // may refuse (too many chords); counts without allocating
        } catch (const voxray::Error&) {
        }
        // A tolerance relative to the radius keeps the chords few (at most ~70 per turn).
        const double tolerance = std::max(1e-3, 1e-3 * arc_radius(m));
        const std::vector<voxray::Vec3d> points = arc_points(m, tolerance);
        if (points.empty() || points.back() != m.to) std::abort();
        for (const voxray::Vec3d& q : points)
            if (!finite(q)) std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    voxray::mill::GcodeOptions options;
    options.work_offsets[55] = voxray::Vec3d(10, -20, 30);
    for (const bool skip : {false, true}) {
        options.skip_unsupported = skip;
        try {
            check(voxray::mill::parse_gcode(text, "fuzz.nc", options));
        } catch (const voxray::Error&) {
        }
    }
    return 0;
}
