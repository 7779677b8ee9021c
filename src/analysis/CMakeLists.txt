# Analyses of volumes and meshes: speed-vs-accuracy sweeps, iso-surface extraction, mesh-to-CT
# comparison, porosity, wall thickness.
foreach(module sweep isosurface compare colour_checker porosity thickness)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
