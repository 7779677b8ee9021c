# The OCIO config is embedded: its text becomes a string literal in a generated .cpp. Re-run
# the configure step when the .ocio file changes (file(READ) alone would not notice).
set(VOXRAY_OCIO_CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/ocio/voxray-config.ocio)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VOXRAY_OCIO_CONFIG_FILE})
file(READ ${VOXRAY_OCIO_CONFIG_FILE} VOXRAY_OCIO_CONFIG_TEXT)
if(VOXRAY_OCIO_CONFIG_TEXT MATCHES "\\)vxocio\"")
  message(FATAL_ERROR "${VOXRAY_OCIO_CONFIG_FILE} contains the raw-string delimiter used to embed it")
endif()
configure_file(ocio/embedded_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ocio_embedded_config.cpp @ONLY)

target_sources(voxray_lib PRIVATE
  film.cpp
  ocio_config.cpp
  image_output.cpp
  write_display_image.cpp
  write_exr.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/ocio_embedded_config.cpp)
