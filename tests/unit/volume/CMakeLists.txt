target_sources(voxray_tests PRIVATE grid_test.cpp)
target_sources(voxray_tests PRIVATE macrocell_bounds_test.cpp reconstruction_test.cpp gradient_estimator_test.cpp failure_regions_test.cpp parse_sampling_test.cpp
            trilinear_batch_test.cpp central_gradient_batch_test.cpp voxel_gradient_batch_test.cpp tricubic_batch_test.cpp
            cell_prefetch_test.cpp gather_offsets_test.cpp occupied_samples_test.cpp)
