target_sources(voxray_lib PRIVATE voxel_type.cpp voxel_buffer.cpp volume.cpp macrocell_grid.cpp sampling.cpp bspline_prefilter.cpp parse_sampling.cpp gradient_statistics.cpp distance_transform.cpp
            simd/trilinear_batch.cpp simd/central_gradient_batch.cpp simd/voxel_gradient_batch.cpp simd/tricubic_batch.cpp simd/occupied_samples.cpp)
add_subdirectory(io)
add_subdirectory(phantom)
add_subdirectory(filters)
add_subdirectory(fields)
# Highway's foreach_target re-includes a SIMD source by its path under src/ once per instruction
# set (a -march=native build compiles only the machine's own, so only a portable build needs it).
# The property must be set in the scope of the target's directory, not this one.
set_source_files_properties(simd/trilinear_batch.cpp simd/central_gradient_batch.cpp simd/voxel_gradient_batch.cpp
                            simd/tricubic_batch.cpp simd/occupied_samples.cpp TARGET_DIRECTORY voxray_lib
                            PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src)
