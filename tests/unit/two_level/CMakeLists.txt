# Two-level volume rendering (seed 001) against hand-computed pixels; the distance transform.
target_sources(voxray_tests PRIVATE two_level_test.cpp two_level_colour_test.cpp distance_transform_test.cpp)
