target_sources(voxray_lib PRIVATE error.cpp progress.cpp)
