# The path tracer's lights, the environment map and the distributions they sample by.
target_sources(voxray_tests PRIVATE distribution_test.cpp light_sample_test.cpp light_irradiance_test.cpp
               light_pdf_integral_test.cpp environment_map_test.cpp environment_load_test.cpp light_sampler_test.cpp
               make_path_lights_test.cpp rect_sampling_test.cpp)
