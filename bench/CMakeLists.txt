# Benchmarks are programs that print figures (STYLE: speed is a benchmark, not a timed test).
add_executable(dvr dvr.cpp)
target_link_libraries(dvr PRIVATE voxray_lib)
add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE voxray_lib)
add_executable(surfaces surfaces.cpp)
target_link_libraries(surfaces PRIVATE voxray_lib)
add_executable(compare compare.cpp)
target_link_libraries(compare PRIVATE voxray_lib)
