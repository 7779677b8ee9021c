target_sources(voxray_lib PRIVATE shade_surface.cpp colormap.cpp simd/blinn_phong_batch.cpp)
# Highway's foreach_target re-includes the SIMD source by its path under src/ (see
# src/volume/CMakeLists.txt); the property is set in the target's directory.
set_source_files_properties(simd/blinn_phong_batch.cpp TARGET_DIRECTORY voxray_lib PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src)
# The path tracer's scattering models: BSDFs and phase functions (bsdf/), lights (lights/).
foreach(part bsdf lights)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
