target_sources(voxray_tests PRIVATE volume_filters_test.cpp parse_filters_test.cpp)
# Until src/volume/CMakeLists.txt has add_subdirectory(filters), build the filter sources into
# the test executable so these tests run; a no-op once the library has them.
get_target_property(voxray_lib_sources voxray_lib SOURCES)
if(NOT "${voxray_lib_sources}" MATCHES "volume/filters/volume_filters.cpp")
  target_sources(voxray_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/volume/filters/volume_filters.cpp
                                      ${PROJECT_SOURCE_DIR}/src/volume/filters/parse_filters.cpp)
endif()
