target_sources(voxray_lib PRIVATE colour_spaces.cpp cie_lab_luv.cpp colour_mode.cpp colour_checker_ohta.cpp)
target_sources(voxray_lib PRIVATE spectrum.cpp cie_tables.cpp rgb_uplift.cpp)
target_sources(voxray_lib PRIVATE spectral_sampling.cpp)
