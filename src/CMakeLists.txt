# One folder per pipeline stage; each adds its sources to libvoxray.
foreach(module core colour volume classify shading camera film mesh csg surface voxelize integrator post scene analysis report mill distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The CLI's subcommands, kept out of libvoxray so tests link without CLI11 parsing code.
add_subdirectory(app)
