# Iso-surface extraction (include/voxray/analysis/iso_field.h, isosurface.h).
target_sources(voxray_lib PRIVATE iso_field.cpp cube_polygons.cpp extract_isosurface.cpp)
