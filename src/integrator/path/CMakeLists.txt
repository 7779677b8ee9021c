target_sources(voxray_lib PRIVATE medium_grids.cpp path_integrator.cpp)
