target_sources(voxray_tests PRIVATE shared_pass_test.cpp)
