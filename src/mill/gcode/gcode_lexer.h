// Internal to the G-code reader: one source line as a list of words (letter + number), with the
// column of each, and the error type a line raises before the file and line are known.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace voxray::mill::gcode_detail {

struct Word {
    char letter = 0;  // upper case
    double value = 0.0;
    int col = 0;      // 1-based column of the letter
};

// What is wrong with one line, at a column; the reader adds file and line.
struct LineError : std::runtime_error {
    LineError(int col_, const std::string& message) : std::runtime_error(message), col(col_) {}
    int col;
};

// The words of one line (without its '\n'). Comments "( ... )" and "; ...", blanks, a leading
// '%' (tape marker) and a leading UTF-8 byte-order mark give no words. Throws LineError.
std::vector<Word> lex_gcode_line(std::string_view line);

}  // namespace voxray::mill::gcode_detail
