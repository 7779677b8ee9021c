target_sources(voxray_tests PRIVATE
  ocio_config_test.cpp
  display_output_test.cpp
  exr_output_test.cpp
  atomic_write_test.cpp
  working_space_output_test.cpp
  pixel_words_test.cpp)
