# The path tracer's lights (include/voxray/shading/lights/, docs/lights.md).
target_sources(voxray_lib PRIVATE directional_light.cpp sphere_light.cpp rect_light.cpp spherical_rect.cpp environment_map.cpp
               load_environment_map.cpp environment_light.cpp make_path_lights.cpp light_sampler.cpp)
