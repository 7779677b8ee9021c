# The G-code reader of voxray mill (issue 8): include/voxray/mill/gcode/gcode.h, docs/gcode.md.
target_sources(voxray_lib PRIVATE gcode_lexer.cpp gcode_codes.cpp gcode_parser.cpp arc_chords.cpp program_summary.cpp)
