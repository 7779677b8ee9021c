target_sources(voxray_lib PRIVATE colour_checker.cpp)
