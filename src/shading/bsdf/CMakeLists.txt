# BSDFs and phase functions (include/voxray/shading/bsdf/); the header-only ones need no source.
target_sources(voxray_lib PRIVATE fresnel.cpp metals.cpp rough_conductor.cpp rough_dielectric.cpp rough_plastic.cpp
               diffuse_specular.cpp surface_bsdf.cpp dispersion.cpp)
