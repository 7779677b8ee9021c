target_sources(voxray_lib PRIVATE linear_classification.cpp levoy_classification.cpp transfer_functions.cpp parse_classifiers.cpp parse_medium.cpp object_map.cpp opacity_table.cpp simd/linear_material_batch.cpp simd/opacity_table_lookup.cpp)
# Highway re-includes the SIMD source by its path under src/ (see src/volume/CMakeLists.txt).
set_source_files_properties(simd/linear_material_batch.cpp simd/opacity_table_lookup.cpp TARGET_DIRECTORY voxray_lib PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src)
