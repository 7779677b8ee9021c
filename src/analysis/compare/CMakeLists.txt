# voxray compare: a mesh against the sub-voxel iso-surface of the volume it came from.
target_sources(voxray_lib PRIVATE iso_threshold.cpp polarity.cpp surface_samples.cpp closest_points.cpp deviation.cpp deviation_stats.cpp
            overlap.cpp regions.cpp compare.cpp compare_report.cpp)
# Rigid/scaled ICP and unit/axis-convention hints.
include(${CMAKE_CURRENT_LIST_DIR}/alignment.cmake OPTIONAL)
