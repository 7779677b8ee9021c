target_sources(voxray_tests PRIVATE post_filters_test.cpp parse_post_test.cpp denoise_test.cpp)
