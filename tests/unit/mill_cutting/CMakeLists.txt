target_sources(voxray_tests PRIVATE tool_test.cpp tool_table_test.cpp swept_volume_test.cpp stock_test.cpp closed_form_cuts_test.cpp)
