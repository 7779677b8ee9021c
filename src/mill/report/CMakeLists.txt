target_sources(voxray_lib PRIVATE mill_report.cpp mill_json.cpp)
