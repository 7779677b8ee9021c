// Errors that carry where they came from: file:line:col, so a late failure still cites the
// source text (pbrt-v4 error.h, mitsuba3 parser.h). Every parser throws voxray::Error; the CLI
// prints what() and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace voxray {

// A position in an input file. line/col are 1-based; 0 means "unknown" and is not printed.
// Binary formats use byte_offset instead of line/col.
struct SourceLoc {
    std::string file;
    int line = 0;
    int col = 0;
    long long byte_offset = -1;

    std::string str() const;  // "file:line:col", "file:line", "file (byte N)" or "file"
};

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    Error(const SourceLoc& loc, const std::string& message)
        : std::runtime_error(loc.str() + ": " + message), m_loc(loc) {}
    const SourceLoc& loc() const { return m_loc; }

private:
    SourceLoc m_loc;
};

// "did you mean 'x'?" for an unknown name; empty when nothing is close (edit distance <= 2 or
// a shared prefix of three characters).
std::string did_you_mean(std::string_view unknown, const std::vector<std::string>& known);

// Levenshtein distance, for did_you_mean and its tests.
int edit_distance(std::string_view a, std::string_view b);

}  // namespace voxray
