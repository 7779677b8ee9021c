target_sources(voxray_lib PRIVATE voxel_type.cpp voxel_buffer.cpp volume.cpp macrocell_grid.cpp sampling.cpp bspline_prefilter.cpp parse_sampling.cpp gradient_statistics.cpp distance_transform.cpp
            simd/trilinear_batch.cpp)
add_subdirectory(io)
add_subdirectory(phantom)
add_subdirectory(filters)
add_subdirectory(fields)
# Highway's foreach_target re-includes a SIMD source by its path under src/.
set_source_files_properties(simd/trilinear_batch.cpp PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src)
