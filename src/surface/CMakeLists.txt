target_sources(voxray_lib PRIVATE embree_device.cpp)
