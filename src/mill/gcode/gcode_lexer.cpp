// G-code words: a letter, optional blanks, a number ([+-] digits [. digits], or .5, 1.). No
// exponents, parameters (#1), expressions ([1+2]) or named O-words: those are errors that say so.
#include "gcode_lexer.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace voxray::mill::gcode_detail {
namespace {

constexpr size_t kMaxNumberChars = 24;  // sign, digits and point; more is never a real value
constexpr double kMaxMagnitude = 1e9;   // any word; a kilometre in mm is 1e6

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string describe(unsigned char c) {
    if (c >= 0x21 && c < 0x7f) return std::string("'") + char(c) + "'";
    char hex[16];
    std::snprintf(hex, sizeof hex, "byte 0x%02X", unsigned(c));
    return hex;
}

std::string unexpected(unsigned char c) {
    std::string why;
    if (c == '#') why = " (parameters are not supported)";
    else if (c == '[' || c == ']') why = " (expressions are not supported)";
    else if (c == '/') why = " (block delete is not supported)";
    else if (c == '%') why = " ('%' is a tape marker only alone at the start of a line)";
    else if (c == ')') why = " (a comment closes without opening)";
    else if (std::isdigit(c) || c == '.' || c == '-' || c == '+') why = " (a number must follow a letter)";
    return "unexpected " + describe(c) + why;
}

// Reads the number at line[i...]; i is left after it.
double read_number(std::string_view line, size_t& i, char letter, int letter_col) {
    const size_t start = i;
    if (i < line.size() && (line[i] == '+' || line[i] == '-')) ++i;
    size_t digits = 0, points = 0;
    while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.')) {
        (line[i] == '.' ? points : digits) += 1;
        ++i;
    }
    const std::string_view text = line.substr(start, i - start);
    const std::string word = std::string(1, letter);
    if (digits == 0) {
        const std::string got = start < line.size() ? describe(static_cast<unsigned char>(line[start])) : "the end of the line";
        throw LineError(letter_col, word + ": expected a number after the letter, got " + got);
    }
    if (points > 1) throw LineError(letter_col, word + ": malformed number '" + std::string(text) + "'");
    if (text.size() > kMaxNumberChars)
        throw LineError(letter_col, word + ": number of " + std::to_string(text.size()) + " characters; at most " +
                                        std::to_string(kMaxNumberChars) + " are accepted");
    if (i < line.size() && (line[i] == 'e' || line[i] == 'E') && i + 1 < line.size() &&
        (std::isdigit(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '-' || line[i + 1] == '+'))
        throw LineError(letter_col, word + ": exponents are not G-code ('" + std::string(text) + "e...')");
    // from_chars refuses a leading '+', so the sign is stripped and applied here.
    std::string_view body = text;
    const bool negative = body[0] == '-';
    if (body[0] == '+' || body[0] == '-') body.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value, std::chars_format::fixed);
    if (ec != std::errc() || end != body.data() + body.size() || !std::isfinite(value))
        throw LineError(letter_col, word + ": malformed number '" + std::string(text) + "'");
    if (value >= kMaxMagnitude)
        throw LineError(letter_col, word + std::string(text) + ": out of range (the magnitude must be below 1e9)");
    return negative ? -value : value;
}

}  // namespace

std::vector<Word> lex_gcode_line(std::string_view line) {
    std::vector<Word> words;
    size_t i = 0;
    if (line.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // UTF-8 byte-order mark
    while (i < line.size() && blank(line[i])) ++i;
    if (i < line.size() && line[i] == '%') return words;  // tape marker line
    while (i < line.size()) {
        const unsigned char c = static_cast<unsigned char>(line[i]);
        const int col = int(i) + 1;
        if (blank(char(c))) {
            ++i;
        } else if (c == ';') {
            break;
        } else if (c == '(') {
            const size_t close = line.find(')', i + 1);
            if (close == std::string_view::npos) throw LineError(col, "comment '(' is not closed on its line");
            const size_t nested = line.find('(', i + 1);
            if (nested < close) throw LineError(int(nested) + 1, "comments do not nest: '(' inside a comment");
            i = close + 1;
        } else if (std::isalpha(c)) {
            const char letter = char(std::toupper(c));
            ++i;
            while (i < line.size() && blank(line[i])) ++i;
            const double value = read_number(line, i, letter, col);
            words.push_back({letter, value, col});
        } else {
            throw LineError(col, unexpected(c));
        }
    }
    return words;
}

}  // namespace voxray::mill::gcode_detail
