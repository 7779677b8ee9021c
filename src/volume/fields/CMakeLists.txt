target_sources(voxray_lib PRIVATE derive_field.cpp field_cache.cpp)
