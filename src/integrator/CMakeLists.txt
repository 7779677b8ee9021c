target_sources(voxray_lib PRIVATE dvr.cpp make_integrator.cpp render.cpp parse_render.cpp)
