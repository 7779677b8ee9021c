# Rigid/scaled ICP and unit/axis-convention hints (included from CMakeLists.txt).
target_sources(voxray_lib PRIVATE ${CMAKE_CURRENT_LIST_DIR}/icp.cpp ${CMAKE_CURRENT_LIST_DIR}/global_alignment.cpp
            ${CMAKE_CURRENT_LIST_DIR}/space_hints.cpp ${CMAKE_CURRENT_LIST_DIR}/transform_file.cpp)
