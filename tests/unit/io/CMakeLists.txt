target_sources(voxray_tests PRIVATE shared_data_test.cpp)
