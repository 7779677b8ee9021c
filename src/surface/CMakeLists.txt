target_sources(voxray_lib PRIVATE embree_device.cpp surface_scene.cpp)
target_sources(voxray_lib PRIVATE mesh_bvh.cpp mesh_span_tracer.cpp)
