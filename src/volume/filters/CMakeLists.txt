target_sources(voxray_lib PRIVATE volume_filters.cpp parse_filters.cpp)
