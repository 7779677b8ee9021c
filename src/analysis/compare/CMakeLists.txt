# voxray compare: a mesh against the sub-voxel iso-surface of the volume it came from.
target_sources(voxray_lib PRIVATE iso_threshold.cpp)
