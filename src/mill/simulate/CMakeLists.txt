target_sources(voxray_lib PRIVATE mill_job.cpp simulate.cpp mill_run.cpp)
