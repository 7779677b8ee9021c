# voxray mill (issue 8): G-code programs (gcode/) and the voxel stock they cut (cutting/).
foreach(part gcode cutting simulate verify report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
