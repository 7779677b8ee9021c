target_sources(voxray_tests PRIVATE iso_threshold_test.cpp compare_accuracy_test.cpp closest_points_test.cpp)
include(${CMAKE_CURRENT_LIST_DIR}/alignment_tests.cmake OPTIONAL)
