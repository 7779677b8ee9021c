// make_path_lights: scene light descriptions to PathLights, with the checks the path tracer
// needs (make_path_lights.h).
#include "voxray/shading/lights/make_path_lights.h"

#include <cmath>

namespace voxray {

namespace {

bool finite(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string vec_str(const Vec3f& v) {
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

// colour x intensity must be a light, not a sink.
Vec3f checked_radiance(const Light& l) {
    const Vec3f L = l.radiance();
    if (!finite(L) || L.x < 0.f || L.y < 0.f || L.z < 0.f)
        throw Error(l.loc, "light colour x intensity is " + vec_str(L) + "; it must be finite and >= 0");
    return L;
}

Vec3f checked_direction(const Vec3f& d, const SourceLoc& loc, const char* what) {
    if (!finite(d) || !(glm::dot(d, d) > 0.f))
        throw Error(loc, std::string(what) + " is " + vec_str(d) + "; it must be a non-zero direction");
    return glm::normalize(d);
}

PathLight make_directional(const Light& l, const Vec3f& travel) {
    const float r = l.angular_radius;
    if (!std::isfinite(r) || r < 0.f || r >= 0.5f * kPiF)
        throw Error(l.loc, "angular_radius is " + std::to_string(r) +
                               " radians; it must be in [0, pi/2) (the Sun is 0.00465, 0 a delta light)");
    return DirectionalLight(travel, checked_radiance(l), r);
}

PathLight make_sphere(const Light& l) {
    if (!std::isfinite(l.radius) || !(l.radius > 0.f))
        throw Error(l.loc, "sphere light radius is " + std::to_string(l.radius) + " mm; it must be > 0");
    if (!finite(l.position)) throw Error(l.loc, "sphere light position is " + vec_str(l.position));
    return SphereLight(l.position, l.radius, checked_radiance(l));
}

PathLight make_rect(const Light& l) {
    const Vec3f n = glm::cross(l.edge_u, l.edge_v);
    if (!finite(l.edge_u) || !finite(l.edge_v) || !(glm::length(n) > 0.f))
        throw Error(l.loc, "rect light edges edge_u " + vec_str(l.edge_u) + " and edge_v " + vec_str(l.edge_v) +
                               " span no area; they must be non-zero and not parallel (mm)");
    if (!finite(l.position)) throw Error(l.loc, "rect light position is " + vec_str(l.position));
    return RectLight(l.position, l.edge_u, l.edge_v, checked_radiance(l), l.two_sided);
}

}  // namespace

std::shared_ptr<const EnvironmentMap> EnvironmentMapCache::get(const std::string& path, const SourceLoc& loc) {
    auto it = m_maps.find(path);
    if (it != m_maps.end()) return it->second;
    auto map = load_environment_map(path, loc);
    m_maps.emplace(path, map);
    return map;
}

Vec3f ambient_radiance(const Light& light, EnvironmentMapCache& maps) {
    if (light.headlight) return Vec3f(0.f);
    if (light.type == LightType::ambient) return light.radiance();
    if (light.type != LightType::environment) return Vec3f(0.f);
    if (light.file.empty()) return light.radiance();
    return light.radiance() * maps.get(light.file, light.loc)->mean_radiance();
}

std::vector<PathLight> make_path_lights(const std::vector<Light>& lights, const Vec3f& camera_forward,
                                        EnvironmentMapCache* maps) {
    EnvironmentMapCache local;
    if (!maps) maps = &local;
    std::vector<PathLight> out;
    bool has_environment = false;
    Vec3f uniform(0.f);
    const Light* mapped = nullptr;  // the one environment with a map
    std::shared_ptr<const EnvironmentMap> map;

    for (const Light& l : lights) {
        if (l.headlight) {
            out.push_back(make_directional(l, checked_direction(camera_forward, l.loc, "the camera's forward direction")));
            continue;
        }
        switch (l.type) {
            case LightType::directional:
                out.push_back(make_directional(l, checked_direction(l.direction, l.loc, "directional light direction")));
                break;
            case LightType::point:
                if (!finite(l.position)) throw Error(l.loc, "point light position is " + vec_str(l.position));
                out.push_back(PointLight(l.position, checked_radiance(l)));
                break;
            case LightType::sphere: out.push_back(make_sphere(l)); break;
            case LightType::rect: out.push_back(make_rect(l)); break;
            case LightType::ambient:
                has_environment = true;
                uniform += checked_radiance(l);
                break;
            case LightType::environment:
                has_environment = true;
                if (l.file.empty()) {
                    uniform += checked_radiance(l);
                    break;
                }
                if (mapped)
                    throw Error(l.loc, "a second environment map ('" + l.file + "'); the scene may have one, and has '" +
                                           mapped->file + "' at " + mapped->loc.str() +
                                           " (uniform environment and ambient lights may be added to it)");
                checked_radiance(l);
                if (!std::isfinite(l.rotation_deg))
                    throw Error(l.loc, "environment rotation_deg is " + std::to_string(l.rotation_deg));
                mapped = &l;
                map = maps->get(l.file, l.loc);
                break;
        }
    }
    if (mapped)
        out.push_back(EnvironmentLight(map, mapped->radiance(), mapped->rotation_deg, uniform));
    else if (has_environment)
        out.push_back(EnvironmentLight(uniform));
    return out;
}

}  // namespace voxray
