target_sources(voxray_tests PRIVATE sampler_test.cpp dvr_render_test.cpp shading_test.cpp)
