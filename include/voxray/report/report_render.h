// How an analysis report draws its views (`voxray compare` and `voxray mill`, --render and
// --spp): the ray caster, quick and the default, or the path tracer for photoreal hybrid views.
// Both get the same lighting -- a headlight, a fill from above and some ambient light -- read by
// each integrator in its own units (shading/light.h), scaled so the two look alike: the path
// tracer takes irradiance pi times the ray caster's intensity (a white Lambertian surface facing
// a unit light shows 1 in both).
#pragma once

#include <string>

namespace voxray::report {

enum class ReportIntegrator { ray_caster, path };

struct ReportRender {
    ReportIntegrator integrator = ReportIntegrator::ray_caster;
    int spp = 0;  // samples per pixel; 0: the report's default (the path tracer: 64)
};

// "ray" | "path" -> ReportIntegrator; false for anything else.
bool parse_report_integrator(const std::string& name, ReportIntegrator& out);

// The samples per pixel a view takes: r.spp, else ray_caster_spp or 64 for the path tracer.
int report_spp(const ReportRender& r, int ray_caster_spp);

// The [render] table and the [[light]]s of a view, as scene text. `headlight`, `fill` (a
// directional light travelling along (0.3, 0.5, -0.8)) and `ambient` are ray-caster intensities.
std::string report_render_and_lights(const ReportRender& r, bool shadows, float headlight, float fill, float ambient);

}  // namespace voxray::report
