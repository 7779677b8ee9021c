# Progressive rendering for the path tracer: passes to a sample, time or noise budget, the
# image's error estimated from two half buffers (include/voxray/integrator/progressive.h).
target_sources(voxray_lib PRIVATE half_buffers.cpp progressive_render.cpp resume_file.cpp spectral_passes.cpp)
