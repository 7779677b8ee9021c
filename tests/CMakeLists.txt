include(GoogleTest)
add_executable(voxray_tests)
target_link_libraries(voxray_tests PRIVATE voxray_lib GTest::gtest_main)
target_compile_definitions(voxray_tests PRIVATE VOXRAY_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# One folder per module; each adds its test files to voxray_tests.
add_subdirectory(unit)
add_subdirectory(render)
gtest_discover_tests(voxray_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The binary end to end, as a user runs it.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:voxray>)
set_tests_properties(cli PROPERTIES TIMEOUT 300)
add_test(NAME mesh_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh_cli_test.sh $<TARGET_FILE:voxray>)
