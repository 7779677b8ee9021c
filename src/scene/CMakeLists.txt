target_sources(voxray_lib PRIVATE toml_reader.cpp overrides.cpp parse_transform.cpp parse_colour.cpp parse_surfaces.cpp parse_dispersion.cpp parse_objects.cpp parse_volume_source.cpp parse_fields.cpp build_fields.cpp build_surfaces.cpp parse_scene.cpp build_scene.cpp scene_palette.cpp spectral_palette.cpp default_scene.cpp auto_scene.cpp classified_extinction.cpp source_tables.cpp scene_fingerprint.cpp)

# Embed scenes/default.toml as a raw string literal, regenerated when the file changes.
set(_default_scene ${PROJECT_SOURCE_DIR}/scenes/default.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_default_scene})
file(READ ${_default_scene} VOXRAY_DEFAULT_SCENE)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scene.inc
     CONTENT "R\"voxray_scene(@VOXRAY_DEFAULT_SCENE@)voxray_scene\"" @ONLY)
target_include_directories(voxray_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
