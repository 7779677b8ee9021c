# BSDF and phase function tests; chi2.h is the reusable chi-square harness.
target_sources(voxray_tests PRIVATE chi2_harness_test.cpp bsdf_chi2_test.cpp bsdf_consistency_test.cpp
               bsdf_energy_test.cpp bsdf_closed_form_test.cpp phase_function_test.cpp surface_bsdf_test.cpp
               dispersion_test.cpp colour_lanes_test.cpp)
