cmake_minimum_required(VERSION 3.25)
project(voxray VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Photoreal CPU ray tracer for voxel data with surfaces, that measures what it shows")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VOXRAY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VOXRAY_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(VOXRAY_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VOXRAY_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
option(VOXRAY_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
option(VOXRAY_MPI "Share renders over the ranks of an MPI job (mpirun; docs/distributed.md); used when an MPI is found" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/dependencies.cmake)

# Flags live in interface targets, not in global variables (STYLE habit 14).
add_library(voxray_flags INTERFACE)
target_compile_options(voxray_flags INTERFACE -Wall -Wextra -Wno-unused-parameter)
if(VOXRAY_NATIVE AND NOT VOXRAY_SANITIZE)
  target_compile_options(voxray_flags INTERFACE -march=native)
endif()
if(VOXRAY_SANITIZE)
  target_compile_options(voxray_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(voxray_flags INTERFACE -fsanitize=address,undefined)
endif()
if(VOXRAY_FUZZ)
  # Coverage for libFuzzer plus ASan/UBSan on every library object; the fuzzers themselves link
  # -fsanitize=fuzzer (tests/fuzz). UB aborts so that the fuzzer reports it as a crash.
  target_compile_options(voxray_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(voxray_flags INTERFACE -fsanitize=address,undefined)
endif()

# libvoxray: every stage. Each src/<module>/CMakeLists.txt adds its own files.
add_library(voxray_lib STATIC)
set_target_properties(voxray_lib PROPERTIES OUTPUT_NAME voxray)
target_include_directories(voxray_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(voxray_lib PUBLIC VOXRAY_VERSION="${PROJECT_VERSION}"
                           VOXRAY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(voxray_lib PUBLIC voxray_flags glm::glm TBB::tbb ZLIB::ZLIB
                      OpenImageIO::OpenImageIO OpenColorIO::OpenColorIO
                      tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      embree tinyobjloader::tinyobjloader hwy::hwy voxray_lib3mf voxray_gdcm voxray_openvdb)
add_subdirectory(src)
# MPI through its C API (Open MPI: libopenmpi-dev). Without it voxray is the same program, one
# process per run (src/distributed/ranks.cpp has both).
set(VOXRAY_HAVE_MPI OFF)
if(VOXRAY_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(VOXRAY_HAVE_MPI ON)
    # Only ranks.cpp includes mpi.h: its include path and define go to that file alone, so the
    # rest of the library compiles the same with or without MPI (and ccache keeps its objects).
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/distributed/ranks.cpp PROPERTIES
                                INCLUDE_DIRECTORIES "${MPI_C_INCLUDE_DIRS}" COMPILE_DEFINITIONS "VOXRAY_HAVE_MPI=1")
    target_link_libraries(voxray_lib PRIVATE $<LINK_ONLY:MPI::MPI_C>)
  else()
    message(STATUS "voxray: no MPI found (Debian: libopenmpi-dev); building without distributed renders")
  endif()
endif()

add_executable(voxray src/app/main.cpp)
target_link_libraries(voxray PRIVATE voxray_lib voxray_app CLI11::CLI11)

if(VOXRAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VOXRAY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(VOXRAY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
