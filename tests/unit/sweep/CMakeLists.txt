target_sources(voxray_tests PRIVATE sweep_plan_test.cpp delta_e_test.cpp sweep_output_test.cpp)
