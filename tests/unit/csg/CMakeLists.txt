target_sources(voxray_tests PRIVATE
  csg_robustness_test.cpp
  csg_solid_test.cpp
  csg_accuracy_test.cpp
  parse_csg_test.cpp
  span_list_test.cpp)
