target_sources(voxray_lib PRIVATE camera.cpp)
