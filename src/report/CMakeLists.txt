# Self-contained HTML reports (compare, mill): escaping and embedding, SVG charts, the page.
target_sources(voxray_lib PRIVATE
  embed.cpp
  number_text.cpp
  svg_format.cpp
  svg_histogram.cpp
  svg_colour_legend.cpp
  svg_scatter.cpp
  label_placement.cpp
  page_template.cpp
  html_report.cpp
  report_render.cpp
  view_renders.cpp)
