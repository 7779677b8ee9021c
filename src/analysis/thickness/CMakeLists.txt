# voxray thickness: local wall thickness (ray and sphere methods) on a mesh or a CT's iso-surface.
target_sources(voxray_lib PRIVATE thickness_points.cpp ray_thickness.cpp sphere_thickness.cpp thickness_regions.cpp
            thickness_stats.cpp thickness.cpp thickness_json.cpp thickness_report.cpp)
