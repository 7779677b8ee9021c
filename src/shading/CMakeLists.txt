target_sources(voxray_lib PRIVATE shade_surface.cpp colormap.cpp)
# The path tracer's scattering models: BSDFs and phase functions (bsdf/), lights (lights/).
foreach(part bsdf lights)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
