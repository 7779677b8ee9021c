# libFuzzer targets (configure with clang and -DVOXRAY_FUZZ=ON; scripts/run-fuzzers.sh does it).
# The top-level CMakeLists compiles everything with -fsanitize=fuzzer-no-link,address,undefined
# when VOXRAY_FUZZ is on; here each fuzzer links with -fsanitize=fuzzer,address,undefined.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VOXRAY_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, or run scripts/run-fuzzers.sh")
endif()

# Only what the volume readers need, so a fuzz build does not compile the whole renderer:
# src/core, src/volume and src/volume/io (taken from voxray_lib's own source list), and the
# number formatting their messages share with the reports (src/report/number_text.cpp).
get_target_property(_voxray_sources voxray_lib SOURCES)
set(_fuzz_sources)
foreach(_src IN LISTS _voxray_sources)
  # src/volume/*.cpp (not its subfolders) so that whatever Volume is built from comes along;
  # objects a fuzzer does not use are never linked.
  if(_src MATCHES "/src/(core|volume|volume/io)/[^/]+\\.cpp$" OR _src MATCHES "/src/report/number_text\\.cpp$")
    list(APPEND _fuzz_sources ${_src})
  endif()
endforeach()
add_library(voxray_fuzz_lib STATIC ${_fuzz_sources})
target_include_directories(voxray_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(voxray_fuzz_lib PUBLIC VOXRAY_VERSION="${PROJECT_VERSION}"
                           VOXRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(voxray_fuzz_lib PUBLIC voxray_flags glm::glm TBB::tbb ZLIB::ZLIB OpenImageIO::OpenImageIO
                      nlohmann_json::nlohmann_json voxray_gdcm voxray_openvdb)

add_custom_target(voxray_fuzzers)
set_property(GLOBAL PROPERTY VOXRAY_FUZZERS "")

# voxray_add_fuzzer(name source [LIBS lib...]): one libFuzzer executable. LIBS defaults to the
# small reader library; a fuzzer of other stages passes LIBS voxray_lib. Every fuzzer is built
# by the voxray_fuzzers target and run by scripts/run-fuzzers.sh.
function(voxray_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(NOT ARG_LIBS)
    set(ARG_LIBS voxray_fuzz_lib)
  endif()
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(voxray_fuzzers ${name})
  set_property(GLOBAL APPEND PROPERTY VOXRAY_FUZZERS ${name})
endfunction()

voxray_add_fuzzer(fuzz_nrrd fuzz_nrrd.cpp)
voxray_add_fuzzer(fuzz_metaimage fuzz_metaimage.cpp)
voxray_add_fuzzer(fuzz_nifti fuzz_nifti.cpp)
voxray_add_fuzzer(fuzz_raw fuzz_raw.cpp)
voxray_add_fuzzer(fuzz_tiff fuzz_tiff.cpp)
voxray_add_fuzzer(fuzz_dicom fuzz_dicom.cpp)
voxray_add_fuzzer(fuzz_vdb fuzz_vdb.cpp)

# The scene parser: its own small library (scene parsing, classification, phantom specs) so the
# fuzz build still compiles no renderer.
set(_scene_sources)
foreach(_src IN LISTS _voxray_sources)
  if(_src MATCHES "/src/scene/(toml_reader|overrides|parse_scene|source_tables|parse_surfaces|parse_dispersion|parse_objects|parse_fields|parse_volume_source|parse_colour|parse_transform|default_scene)\\.cpp$"
     OR _src MATCHES "/src/csg/(parse_csg|primitives/[^/]+)\\.cpp$" OR _src MATCHES "/src/voxelize/voxelize_mode\\.cpp$"
     OR _src MATCHES "/src/shading/colormap\\.cpp$" OR _src MATCHES "/src/shading/bsdf/(metals|dispersion)\\.cpp$"
     OR _src MATCHES "/src/colour/[^/]+\\.cpp$"
     OR _src MATCHES "/src/integrator/parse_render\\.cpp$" OR _src MATCHES "/src/volume/(distance_transform|fields/derive_field)\\.cpp$"
     OR _src MATCHES "/src/(classify|volume/phantom|volume/filters|post)/[^/]+\\.cpp$"
     OR _src MATCHES "/src/mill/simulate/mill_job\\.cpp$" OR _src MATCHES "/src/mill/cutting/(tool|tool_table)\\.cpp$")
    list(APPEND _scene_sources ${_src})
  endif()
endforeach()
add_library(voxray_fuzz_scene_lib STATIC ${_scene_sources})
target_include_directories(voxray_fuzz_scene_lib PRIVATE ${PROJECT_BINARY_DIR}/src/scene/generated)
target_link_libraries(voxray_fuzz_scene_lib PUBLIC voxray_fuzz_lib tomlplusplus::tomlplusplus)
voxray_add_fuzzer(fuzz_scene fuzz_scene.cpp LIBS voxray_fuzz_scene_lib)

# The mesh readers: src/core and src/mesh, with the libraries the readers use (OBJ, 3MF, gzip).
set(_mesh_sources ${_voxray_sources})
list(FILTER _mesh_sources INCLUDE REGEX "/src/(core|mesh)/[^/]+\\.cpp$")
add_library(voxray_fuzz_mesh_lib STATIC ${_mesh_sources})
target_include_directories(voxray_fuzz_mesh_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(voxray_fuzz_mesh_lib PUBLIC voxray_flags glm::glm TBB::tbb ZLIB::ZLIB
                      tinyobjloader::tinyobjloader voxray_lib3mf)
voxray_add_fuzzer(fuzz_mesh fuzz_mesh.cpp LIBS voxray_fuzz_mesh_lib)

# The G-code reader of voxray mill: src/core and src/mill/gcode only.
set(_gcode_sources ${_voxray_sources})
list(FILTER _gcode_sources INCLUDE REGEX "/src/(core|mill/gcode)/[^/]+\\.cpp$")
add_library(voxray_fuzz_gcode_lib STATIC ${_gcode_sources})
target_include_directories(voxray_fuzz_gcode_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(voxray_fuzz_gcode_lib PUBLIC voxray_flags glm::glm TBB::tbb)
voxray_add_fuzzer(fuzz_gcode fuzz_gcode.cpp LIBS voxray_fuzz_gcode_lib)

# The alignment files of voxray compare (--initial-transform): src/core and the reader alone.
set(_transform_sources ${_voxray_sources})
list(FILTER _transform_sources INCLUDE REGEX "/src/(core/[^/]+|analysis/compare/transform_file)\\.cpp$")
add_library(voxray_fuzz_transform_lib STATIC ${_transform_sources})
target_include_directories(voxray_fuzz_transform_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(voxray_fuzz_transform_lib PUBLIC voxray_flags glm::glm TBB::tbb)
voxray_add_fuzzer(fuzz_transform fuzz_transform.cpp LIBS voxray_fuzz_transform_lib)

# Environment maps of the path tracer: src/core and the map reader with its distribution.
set(_env_sources ${_voxray_sources})
list(FILTER _env_sources INCLUDE REGEX "/src/(core/[^/]+|shading/lights/(environment_map|load_environment_map))\\.cpp$")
add_library(voxray_fuzz_env_lib STATIC ${_env_sources})
target_include_directories(voxray_fuzz_env_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(voxray_fuzz_env_lib PUBLIC voxray_flags glm::glm TBB::tbb OpenImageIO::OpenImageIO)
voxray_add_fuzzer(fuzz_environment_map fuzz_environment_map.cpp LIBS voxray_fuzz_env_lib)
