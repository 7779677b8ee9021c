include(GoogleTest)
add_executable(voxray_tests)
target_link_libraries(voxray_tests PRIVATE voxray_lib GTest::gtest_main)
target_compile_definitions(voxray_tests PRIVATE VOXRAY_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# One folder per module; each adds its test files to voxray_tests.
add_subdirectory(unit)
add_subdirectory(render)
# Under the sanitizers, third-party leaks we cannot fix are suppressed by name (tests/lsan.supp).
set(VOXRAY_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
gtest_discover_tests(voxray_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "${VOXRAY_TEST_ENV}")

# The binary end to end, as a user runs it.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:voxray>)
set_tests_properties(cli PROPERTIES TIMEOUT 300)
add_test(NAME mesh_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh_cli_test.sh $<TARGET_FILE:voxray>)
add_test(NAME compare_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
add_test(NAME mill_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mill_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
add_test(NAME porosity_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/porosity_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
add_test(NAME thickness_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/thickness_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
add_test(NAME dicom_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/dicom_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
add_test(NAME vdb_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/vdb_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
add_test(NAME resume_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
set_tests_properties(compare_cli mill_cli porosity_cli thickness_cli dicom_cli vdb_cli resume_cli PROPERTIES TIMEOUT 300)
# Distributed renders under mpirun (a build with MPI only).
if(VOXRAY_HAVE_MPI)
  add_test(NAME mpi_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_cli_test.sh $<TARGET_FILE:voxray> ${PROJECT_SOURCE_DIR})
  # Under the sanitizers, without leak checks: Open MPI 4.1 unloads its components at
  # MPI_Finalize, so the buffers they leave have no module name to suppress them by. The
  # single-process paths keep their leak checks in the other tests.
  set_tests_properties(mpi_cli PROPERTIES TIMEOUT 600 ENVIRONMENT "${VOXRAY_TEST_ENV};ASAN_OPTIONS=detect_leaks=0")
endif()

# The HTML report in a real browser (headless Chromium): every image decodes, no script or
# console errors, and a screenshot is left in the build dir. The broken variants must fail.
add_subdirectory(browser)
set(VOXRAY_BROWSER_TEST bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.sh $<TARGET_FILE:voxray_sample_report>
    ${PROJECT_SOURCE_DIR}/scripts/check-report-in-browser.sh)
set(VOXRAY_REPORTS ${CMAKE_CURRENT_BINARY_DIR}/browser/reports)
add_test(NAME browser_report COMMAND ${VOXRAY_BROWSER_TEST} ${VOXRAY_REPORTS} good)
add_test(NAME browser_report_broken_image COMMAND ${VOXRAY_BROWSER_TEST} ${VOXRAY_REPORTS} broken-image
         "only [0-9]+ of [0-9]+ images loaded")
add_test(NAME browser_report_truncated_image COMMAND ${VOXRAY_BROWSER_TEST} ${VOXRAY_REPORTS} truncated-image
         "embedded PNG 3 of 3: chunk b'IDAT' cut short")
add_test(NAME browser_report_script_error COMMAND ${VOXRAY_BROWSER_TEST} ${VOXRAY_REPORTS} script-error "Uncaught ReferenceError")
add_test(NAME browser_report_console_error COMMAND ${VOXRAY_BROWSER_TEST} ${VOXRAY_REPORTS} console-error
         "a deliberate console error")
add_test(NAME browser_report_without_chromium COMMAND ${CMAKE_COMMAND} -E env VOXRAY_CHROMIUM=/nonexistent/chromium
         ${VOXRAY_BROWSER_TEST} ${VOXRAY_REPORTS}/without-chromium good "install chromium \\(scripts/install-deps.sh\\)")
# Each starts Chromium once or twice (about a second each); RUN_SERIAL keeps them off the
# cores of the other tests.
set_tests_properties(browser_report browser_report_broken_image browser_report_truncated_image browser_report_script_error
                     browser_report_console_error browser_report_without_chromium PROPERTIES TIMEOUT 180 RUN_SERIAL ON)
