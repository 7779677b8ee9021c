// Turns the scene's [[light]] descriptions (shading/light.h) into the path tracer's lights,
// checking what only the path tracer reads (each failure an Error at the light's table):
//   headlight            -> a directional light along the camera's forward direction
//   directional          -> DirectionalLight (angular_radius in [0, pi/2) radians)
//   point                -> PointLight
//   sphere, rect         -> SphereLight (radius > 0), RectLight (edges spanning an area)
//   ambient, environment -> one EnvironmentLight, last in the list: every ambient light and
//                           every environment without a map add up into its uniform radiance;
//                           one environment may have a map (a second map is an error at its
//                           table: two maps cannot share one importance distribution).
// Lights of zero power are kept (LightSampler never picks them). Colour x intensity is the
// light's value in the film's working space, as the scene resolved it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "voxray/shading/light.h"
#include "voxray/shading/lights/path_light.h"

namespace voxray {

// Environment maps by resolved path, so that a scene rendered twice (or the ray caster's
// mean radiance and the path tracer's lights) reads each file once. Not thread-safe: fill it
// while building the scene, before rendering starts.
class EnvironmentMapCache {
public:
    std::shared_ptr<const EnvironmentMap> get(const std::string& path, const SourceLoc& loc);
    size_t size() const { return m_maps.size(); }

private:
    std::map<std::string, std::shared_ptr<const EnvironmentMap>> m_maps;
};

// camera_forward: unit, for headlights. maps: nullptr for a cache of this call only.
std::vector<PathLight> make_path_lights(const std::vector<Light>& lights, const Vec3f& camera_forward,
                                        EnvironmentMapCache* maps = nullptr);

// The ray caster's reading of an ambient or environment light: the constant radiance it adds
// (colour x intensity, times the map's mean radiance for a mapped environment, light.h); 0 for
// every other type. Loads the map through `maps`, so the path tracer reuses it.
Vec3f ambient_radiance(const Light& light, EnvironmentMapCache& maps);

}  // namespace voxray
