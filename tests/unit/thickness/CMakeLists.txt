# Wall thickness against closed forms: meshes (1e-3 relative) and sampled fields (0.1 voxel).
target_sources(voxray_tests PRIVATE thickness_mesh_test.cpp thickness_volume_test.cpp)
