# Tests of ICP and the space hints (included from CMakeLists.txt).
target_sources(voxray_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/icp_test.cpp ${CMAKE_CURRENT_LIST_DIR}/space_hints_test.cpp
            ${CMAKE_CURRENT_LIST_DIR}/registration_test.cpp ${CMAKE_CURRENT_LIST_DIR}/polarity_test.cpp ${CMAKE_CURRENT_LIST_DIR}/transform_file_test.cpp)
