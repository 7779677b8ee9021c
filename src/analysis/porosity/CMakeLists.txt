# voxray porosity: voids and inclusions of a CT, their sub-voxel volumes, shapes and positions.
target_sources(voxray_lib PRIVATE phase_labels.cpp phase_measures.cpp pore_surface.cpp porosity.cpp porosity_report.cpp)
