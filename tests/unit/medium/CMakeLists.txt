# The path tracer's medium: majorants and tracking (white-box: src/integrator/path/ headers).
target_sources(voxray_tests PRIVATE analytic_tracking_test.cpp majorant_test.cpp tracking_test.cpp)
target_include_directories(voxray_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
