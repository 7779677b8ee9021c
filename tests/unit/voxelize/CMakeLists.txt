target_sources(voxray_tests PRIVATE voxelize_test.cpp)
