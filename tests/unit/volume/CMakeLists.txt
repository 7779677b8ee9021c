target_sources(voxray_tests PRIVATE grid_test.cpp)
