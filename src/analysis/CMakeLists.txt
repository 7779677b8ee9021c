# Analyses of volumes and meshes: speed-vs-accuracy sweeps, iso-surface extraction, mesh-to-CT
# comparison.
foreach(module sweep isosurface compare colour_checker porosity)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
