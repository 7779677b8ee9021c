target_sources(voxray_lib PRIVATE error.cpp progress.cpp atomic_file.cpp distribution.cpp large_allocations.cpp)
