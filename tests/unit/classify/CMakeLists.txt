target_sources(voxray_tests PRIVATE linear_opacity_test.cpp levoy_opacity_test.cpp transfer_function_test.cpp
               failure_regions_test.cpp classifier_bounds_test.cpp parse_classifiers_test.cpp
               opacity_table_test.cpp linear_material_batch_test.cpp)
