target_sources(voxray_tests PRIVATE colour_spaces_test.cpp cie_lab_luv_test.cpp colour_mode_test.cpp)
target_sources(voxray_tests PRIVATE spectrum_test.cpp rgb_uplift_test.cpp)
