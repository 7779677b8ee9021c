# Iso-surface field and extraction, against analytic fields and phantoms.
target_sources(voxray_tests PRIVATE iso_field_test.cpp isosurface_test.cpp)
