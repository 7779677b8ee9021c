// Sampling a phantom onto its grid: parallel over slices, noise seeded per voxel, rounding and
// clamping to the voxel type once per voxel.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "phantom_noise.h"
#include "voxray/core/error.h"
#include "voxray/volume/phantom/analytic_fields.h"

namespace voxray {

namespace {

std::string num(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

void validate(const PhantomSpec& s) {
    auto fail = [&](const std::string& what) { throw Error(std::string("phantom '") + phantom_kind_name(s.kind) + "': " + what); };
    if (s.dims.x <= 0 || s.dims.y <= 0 || s.dims.z <= 0)
        fail("dims must be positive, got " + std::to_string(s.dims.x) + "x" + std::to_string(s.dims.y) + "x" +
             std::to_string(s.dims.z));
    if (!(s.spacing.x > 0 && s.spacing.y > 0 && s.spacing.z > 0))
        fail("spacing must be positive (mm)");
    if (!(s.blur_mm >= 0.0) || !std::isfinite(s.blur_mm)) fail("blur must be >= 0 mm, got " + num(s.blur_mm));
    if (!(s.noise >= 0.0) || !std::isfinite(s.noise)) fail("noise must be >= 0, got " + num(s.noise));
    if (!std::isfinite(s.background) || !std::isfinite(s.material)) fail("background and material must be finite");
    if (s.radius_mm < 0.0 || s.minor_radius_mm < 0.0) fail("radii must be >= 0 (0 = automatic)");
    const PhantomSpec r = resolve_phantom_defaults(s);
    if (s.kind == PhantomKind::torus && !(r.minor_radius_mm < r.radius_mm))
        fail("torus tube radius (" + num(r.minor_radius_mm) + " mm) must be smaller than its ring radius (" +
             num(r.radius_mm) + " mm)");
    if (s.kind == PhantomKind::marschner_lobb && !(s.ml_frequency > 0.0 && s.ml_alpha >= 0.0))
        fail("Marschner-Lobb needs frequency > 0 and alpha >= 0");
}

// Round half away from zero and clamp to T's range (as Volume::set_value); floats pass as is.
template <class T> T quantise(double v) {
    if constexpr (std::is_floating_point_v<T>) {
        return T(v);
    } else {
        const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
        if (std::isnan(v)) return T(0);
        return T(std::clamp(std::round(v), lo, hi));
    }
}

}  // namespace

Volume make_phantom(const PhantomSpec& spec) {
    validate(spec);
    Volume volume(phantom_geometry(spec), spec.type);
    volume.name = std::string("phantom:") + phantom_kind_name(spec.kind);
    const auto field = phantom_field(spec);
    const GridGeometry& g = volume.geometry();
    const Vec3i n = spec.dims;

    visit_voxel_type(spec.type, [&](auto tag) {
        using T = decltype(tag);
        T* out = volume.data<T>();
        // One task per block of slices; each voxel's value depends only on its index (the noise
        // is keyed by the linear voxel index), so any partition gives identical bytes.
        tbb::parallel_for(tbb::blocked_range<int>(0, n.z), [&](const tbb::blocked_range<int>& slices) {
            for (int k = slices.begin(); k != slices.end(); ++k)
                for (int j = 0; j < n.y; ++j)
                    for (int i = 0; i < n.x; ++i) {
                        const size_t idx = volume.index(i, j, k);
                        double v = field(g.world_from_index(Vec3d(i, j, k))).value;
                        if (spec.noise > 0.0) v += spec.noise * phantom_noise(spec.seed, idx);
                        out[idx] = quantise<T>(v);
                    }
        });
    });
    volume.update_range();
    return volume;
}

}  // namespace voxray
