target_sources(voxray_lib PRIVATE colour_spaces.cpp)
