target_sources(voxray_tests PRIVATE
  embed_test.cpp
  svg_charts_test.cpp
  html_report_test.cpp
  view_renders_test.cpp)
