# Every dependency is a Debian 12 package; scripts/install-deps.sh installs them. Each
# find_package fails with the package to install, not with a CMake stack trace.
function(voxray_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "voxray needs ${pkg}: install the Debian package '${debian}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endfunction()

voxray_require(glm libglm-dev)
voxray_require(TBB libtbb-dev)
voxray_require(ZLIB zlib1g-dev)
# OIIO's config pulls in Imath's, which names a library only python3-imath ships.
voxray_require(OpenImageIO "libopenimageio-dev python3-imath")
# OpenColorIO's config files sit directly in share/cmake (DEBIAN-NOTES).
voxray_require(OpenColorIO libopencolorio-dev PATHS /usr/share/cmake /usr/lib/x86_64-linux-gnu/cmake)
voxray_require(tomlplusplus libtomlplusplus-dev)
voxray_require(nlohmann_json nlohmann-json3-dev)
voxray_require(CLI11 libcli11-dev)
voxray_require(embree libembree-dev 3)
voxray_require(tinyobjloader libtinyobjloader-dev)
# Google Highway: portable SIMD with dispatch at run time to the CPU's widest instruction set
# (the ray caster's sample batches, docs/performance.md).
voxray_require(hwy libhwy-dev)
# lib3mf ships only a pkg-config file, and that names -lzip, which only libzip-dev provides
# (lib3MF.so links libzip itself): find the library and header folder directly.
find_library(LIB3MF_LIBRARY NAMES 3MF)
find_path(LIB3MF_INCLUDE_DIR NAMES Model/COM/NMR_DLLInterfaces.h PATHS /usr/include/lib3mf)
if(NOT LIB3MF_LIBRARY OR NOT LIB3MF_INCLUDE_DIR)
  message(FATAL_ERROR "voxray needs lib3mf: install the Debian package 'lib3mf-dev' (or run scripts/install-deps.sh)")
endif()
add_library(voxray_lib3mf INTERFACE)
target_link_libraries(voxray_lib3mf INTERFACE ${LIB3MF_LIBRARY})
target_include_directories(voxray_lib3mf SYSTEM INTERFACE ${LIB3MF_INCLUDE_DIR})
# GDCM (DICOM): Debian's GDCMConfig.cmake pulls in VTK and Python targets the -dev package does
# not ship, so link the libraries the readers use directly. MSFF brings its own codecs (JPEG
# lossless, JPEG-LS, JPEG 2000, RLE) as shared-library dependencies.
set(_gdcm_libs)
foreach(_lib gdcmMSFF gdcmDSED gdcmDICT gdcmIOD gdcmCommon)
  find_library(GDCM_${_lib}_LIBRARY NAMES ${_lib})
  if(NOT GDCM_${_lib}_LIBRARY)
    message(FATAL_ERROR "voxray needs GDCM (lib${_lib}): install the Debian package 'libgdcm-dev' "
                        "(or run scripts/install-deps.sh)")
  endif()
  list(APPEND _gdcm_libs ${GDCM_${_lib}_LIBRARY})
endforeach()
find_path(GDCM_INCLUDE_DIR NAMES gdcmImageReader.h PATH_SUFFIXES gdcm-3.0)
if(NOT GDCM_INCLUDE_DIR)
  message(FATAL_ERROR "voxray needs <gdcm-3.0/gdcmImageReader.h>: install the Debian package 'libgdcm-dev'")
endif()
add_library(voxray_gdcm INTERFACE)
target_link_libraries(voxray_gdcm INTERFACE ${_gdcm_libs})
target_include_directories(voxray_gdcm SYSTEM INTERFACE ${GDCM_INCLUDE_DIR})
if(VOXRAY_BUILD_TESTS)
  voxray_require(GTest libgtest-dev)
endif()
if(VOXRAY_BUILD_BENCH)
  voxray_require(benchmark libbenchmark-dev)
endif()

# Two Debian configs name include directories that do not exist, which CMake rejects:
# OIIO's lists /usr/include/opencv4 (libopenimageio-dev does not depend on OpenCV), and
# OpenColorIO's, sitting in /usr/share/cmake, computes its prefix as "/" and names /include.
# Their real headers are in /usr/include, so keep only the directories that exist.
function(voxray_prune_missing_includes target)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    return()
  endif()
  set(existing)
  foreach(dir IN LISTS dirs)
    if(EXISTS "${dir}")
      list(APPEND existing "${dir}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${existing}")
endfunction()
voxray_prune_missing_includes(OpenImageIO::OpenImageIO)
voxray_prune_missing_includes(OpenColorIO::OpenColorIO)

# OpenVDB (src/volume/io/vdb_*.cpp). Debian's FindOpenVDB.cmake wants every optional component
# found too; the shared library links its own TBB, Blosc and Imath, so find the library and
# headers directly. Imath's headers come with OpenImageIO's dependencies above.
find_library(OPENVDB_LIBRARY NAMES openvdb)
find_path(OPENVDB_INCLUDE_DIR NAMES openvdb/openvdb.h)
if(NOT OPENVDB_LIBRARY OR NOT OPENVDB_INCLUDE_DIR)
  message(FATAL_ERROR "voxray needs OpenVDB: install the Debian package 'libopenvdb-dev' (or run scripts/install-deps.sh)")
endif()
# OpenVDB 10's headers include Boost headers that libopenvdb-dev does not depend on.
find_path(OPENVDB_BOOST_INCLUDE_DIR NAMES boost/numeric/conversion/conversion_traits.hpp)
if(NOT OPENVDB_BOOST_INCLUDE_DIR)
  message(FATAL_ERROR "voxray needs the Boost headers OpenVDB includes: install the Debian package 'libboost-dev' "
                      "(or run scripts/install-deps.sh)")
endif()
add_library(voxray_openvdb INTERFACE)
target_link_libraries(voxray_openvdb INTERFACE ${OPENVDB_LIBRARY} TBB::tbb)
target_include_directories(voxray_openvdb SYSTEM INTERFACE ${OPENVDB_INCLUDE_DIR})
