# speed-vs-accuracy sweeps (include/voxray/analysis/sweep.h)
target_sources(voxray_lib PRIVATE sweep_plan.cpp image_error.cpp sweep_output.cpp run_sweep.cpp)
