target_sources(voxray_tests PRIVATE
  analytic_fields_test.cpp
  make_phantom_test.cpp)
