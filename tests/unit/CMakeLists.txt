target_sources(voxray_tests PRIVATE core_error_test.cpp volume_grid_test.cpp)
