// The report views' integrator and lights (report/report_render.h).
#include "voxray/report/report_render.h"

#include <sstream>

namespace voxray::report {

namespace {
constexpr float kPi = 3.14159265f;
// The ray caster's ambient term is weighted by each material's ambient coefficient (0.15 for
// surfaces by default); the path tracer's sky lights every surface fully.
constexpr float kPathAmbient = 0.3f;
}  // namespace

bool parse_report_integrator(const std::string& name, ReportIntegrator& out) {
    if (name == "ray") out = ReportIntegrator::ray_caster;
    else if (name == "path") out = ReportIntegrator::path;
    else return false;
    return true;
}

int report_spp(const ReportRender& r, int ray_caster_spp) {
    if (r.spp > 0) return r.spp;
    return r.integrator == ReportIntegrator::path ? 64 : ray_caster_spp;
}

std::string report_render_and_lights(const ReportRender& r, bool shadows, float headlight, float fill, float ambient) {
    const bool path = r.integrator == ReportIntegrator::path;
    const float scale = path ? kPi : 1.f;
    std::ostringstream s;
    s << "[render]\n";
    if (path) s << "mode = \"path\"\n";
    else s << "shadows = " << (shadows ? "true" : "false") << "\n";
    s << "[[light]]\ntype = \"headlight\"\nintensity = " << headlight * scale << "\n"
      << "[[light]]\ntype = \"directional\"\ndirection = [0.3, 0.5, -0.8]\nintensity = " << fill * scale << "\n"
      << "[[light]]\ntype = \"ambient\"\nintensity = " << (path ? kPathAmbient * ambient : ambient) << "\n";
    return s.str();
}

}  // namespace voxray::report
