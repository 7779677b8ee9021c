target_sources(voxray_lib PRIVATE parse_post.cpp post_kernels.cpp apply_post.cpp denoise_atrous.cpp)
