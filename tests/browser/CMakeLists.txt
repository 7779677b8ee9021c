# The program that writes the sample reports the browser test opens (tests/CMakeLists.txt).
add_executable(voxray_sample_report write_sample_report.cpp)
target_link_libraries(voxray_sample_report PRIVATE voxray_lib)
