target_sources(voxray_tests PRIVATE sampler_test.cpp dvr_render_test.cpp opacity_unit_test.cpp shading_test.cpp ray_mode_test.cpp isosurface_test.cpp
            depth_cue_test.cpp ray_mode_failure_test.cpp blinn_phong_batch_test.cpp tile_spans_test.cpp visible_samples_test.cpp)
