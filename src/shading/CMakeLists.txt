target_sources(voxray_lib PRIVATE shade_surface.cpp colormap.cpp)
