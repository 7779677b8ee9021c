target_sources(voxray_lib PRIVATE verify.cpp cut_by.cpp)
