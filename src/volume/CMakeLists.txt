target_sources(voxray_lib PRIVATE voxel_type.cpp voxel_buffer.cpp volume.cpp macrocell_grid.cpp sampling.cpp bspline_prefilter.cpp parse_sampling.cpp gradient_statistics.cpp distance_transform.cpp)
add_subdirectory(io)
add_subdirectory(phantom)
add_subdirectory(filters)
