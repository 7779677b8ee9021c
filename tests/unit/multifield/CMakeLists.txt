# Multifield classification (seed 004): derived fields against closed forms, the field cache,
# registered fields against hand-computed pixels.
target_sources(voxray_tests PRIVATE derive_field_test.cpp field_cache_test.cpp multifield_render_test.cpp multifield_build_test.cpp)
