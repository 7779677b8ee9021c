# The path tracer end to end against closed forms, furnaces and its own converged reference.
target_sources(voxray_tests PRIVATE furnace_test.cpp closed_form_test.cpp transmittance_test.cpp strategies_test.cpp convergence_test.cpp scene_features_test.cpp progressive_test.cpp resume_test.cpp features_test.cpp
               spectral_path_test.cpp spectral_progressive_test.cpp spectral_colour_checker_test.cpp coloured_absorption_test.cpp
               hero_lanes_test.cpp)
