target_sources(voxray_tests PRIVATE mesh_bvh_test.cpp)
