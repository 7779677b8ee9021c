// The fixed parts of every report page: its style sheet and its load-check script. Private to
// src/report; html_report.cpp assembles the page around them.
#pragma once

#include <string_view>

namespace voxray::report_detail {

// Screen and print CSS: readable body text, right-aligned monospace numbers, figures that do
// not split across printed pages.
std::string_view page_css();

// Counts script errors from the start and, on window load, writes into <body>
//   data-images-loaded="OK/TOTAL"  images complete with naturalWidth > 0, of all <img>
//   data-script-errors="N"         uncaught errors and unhandled rejections so far
// and a sentence into #voxray-report-status. Until load it reads "pending".
std::string_view page_script();

}  // namespace voxray::report_detail
