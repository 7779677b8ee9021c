target_sources(voxray_tests PRIVATE parse_scene_test.cpp)
