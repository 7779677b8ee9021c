# Meshes and CSG solids to volumes.
target_sources(voxray_lib PRIVATE voxelize.cpp voxelize_mode.cpp)
