# voxray mill end to end (mill/simulate, mill/verify, mill/report): small programs on small
# stocks whose residue, gouges and events are known by hand.
target_sources(voxray_tests PRIVATE mill_run_test.cpp mill_job_test.cpp malformed_mill_test.cpp)
