// The line-oriented text headers of NRRD and MetaImage: reading the header bytes (bounded), cutting
// them into lines that know their line number, and turning values into numbers with errors that
// point at file:line:col of the offending token.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "voxray/core/error.h"

namespace voxray::io {

// Headers bigger than this are refused: a real one is a few hundred bytes, a huge one is a
// wrong file (or a fuzzer), and reading it whole would be an unchecked allocation.
constexpr size_t kMaxHeaderBytes = size_t(1) << 20;

struct HeaderLine {
    int number = 0;           // 1-based
    std::string_view text;    // without the line terminator
    size_t end_offset = 0;    // file offset just after this line's terminator
};

// A word inside a header value, with its 1-based column.
struct Token {
    std::string_view text;
    int col = 0;
};

class TextHeader {
public:
    // Reads up to kMaxHeaderBytes from the start of `path` (the data of attached formats follows;
    // only the header part is ever parsed).
    explicit TextHeader(const std::string& path);

    const std::string& path() const { return m_path; }
    uint64_t file_size() const { return m_file_size; }
    const std::string& bytes() const { return m_bytes; }
    // True when the file is longer than what was read.
    bool truncated() const { return m_file_size > m_bytes.size(); }

    // Next line from `offset`; false at the end of the bytes read. A final line without a
    // terminator is only returned when the whole file was read.
    bool next_line(size_t& offset, HeaderLine& line, int& number) const;

    SourceLoc loc(int line, int col = 0) const;
    [[noreturn]] void fail(int line, int col, const std::string& message) const;

private:
    std::string m_path;
    std::string m_bytes;
    uint64_t m_file_size = 0;
};

// Column (1-based) of `part`, which must point into `line`.
int column_of(const HeaderLine& line, std::string_view part);

std::string_view trim(std::string_view s);
// Splits on blanks (spaces, tabs); columns relative to a value that starts at `first_col`.
std::vector<Token> split_words(std::string_view value, int first_col);
// NRRD vectors: "(1,0,0) (0,1,0) none (0,0,1)"; each token is one group including the parentheses.
std::vector<Token> split_vectors(std::string_view value, int first_col);

// Number parsers that throw header.fail(line, token.col, ...) naming `what`.
int64_t parse_int(const TextHeader& h, int line, const Token& t, const char* what);
double parse_double(const TextHeader& h, int line, const Token& t, const char* what);
// "(a,b,c)" -> n doubles; throws when the count differs from n.
std::vector<double> parse_vector(const TextHeader& h, int line, const Token& t, size_t n, const char* what);
bool parse_bool(const TextHeader& h, int line, const Token& t, const char* what);

std::string lower(std::string_view s);

}  // namespace voxray::io
