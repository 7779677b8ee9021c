target_sources(voxray_tests PRIVATE error_test.cpp sobol_test.cpp)
