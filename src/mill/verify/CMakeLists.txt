target_sources(voxray_lib PRIVATE verify.cpp)
