target_sources(voxray_lib PRIVATE film.cpp)
