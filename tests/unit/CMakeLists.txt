# One folder per module; each folder's CMakeLists.txt adds its *_test.cpp files to voxray_tests.
foreach(module core colour volume volume_filters io phantom film classify render_core scene app sweep mesh csg surface voxelize hybrid isosurface report compare two_level post relevance multifield mill_gcode mill_cutting mill bsdf lights medium path porosity thickness distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
