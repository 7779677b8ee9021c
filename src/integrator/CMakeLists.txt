target_sources(voxray_lib PRIVATE dvr.cpp mip.cpp minip.cpp sum.cpp average.cpp isosurface.cpp make_integrator.cpp hybrid.cpp render.cpp
            parse_render.cpp)
