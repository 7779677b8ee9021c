target_sources(voxray_lib PRIVATE dvr.cpp mip.cpp minip.cpp sum.cpp average.cpp isosurface.cpp absorption.cpp make_integrator.cpp hybrid.cpp render.cpp spectral_render.cpp
            parse_render.cpp adaptive.cpp adaptive_relevance.cpp two_level.cpp simd/visible_samples.cpp)
# Highway re-includes the SIMD source by its path under src/ (see src/volume/CMakeLists.txt).
set_source_files_properties(simd/visible_samples.cpp TARGET_DIRECTORY voxray_lib PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src)
# The volumetric path tracer (mode = "path"): its medium, tracking and the integrator.
add_subdirectory(path)
add_subdirectory(progressive)
