#include "text_header.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "data_stream.h"

namespace voxray::io {

TextHeader::TextHeader(const std::string& path) : m_path(path) {
    SourceLoc here;
    here.file = path;
    m_file_size = file_size_or_throw(path, here);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw Error(here, "cannot open the file");
    m_bytes.resize(size_t(std::min<uint64_t>(m_file_size, kMaxHeaderBytes)));
    m_bytes.resize(std::fread(m_bytes.data(), 1, m_bytes.size(), f.get()));
}

bool TextHeader::next_line(size_t& offset, HeaderLine& line, int& number) const {
    if (offset >= m_bytes.size()) return false;
    size_t nl = m_bytes.find('\n', offset);
    size_t end = nl;
    size_t next = nl + 1;
    if (nl == std::string::npos) {
        if (truncated()) fail(number + 1, 0, "header line longer than the " + std::to_string(kMaxHeaderBytes) +
                                                  "-byte header limit (not a header, or missing line breaks?)");
        end = next = m_bytes.size();
    }
    if (end > offset && m_bytes[end - 1] == '\r') --end;
    line.number = ++number;
    line.text = std::string_view(m_bytes).substr(offset, end - offset);
    line.end_offset = next;
    offset = next;
    return true;
}

SourceLoc TextHeader::loc(int line, int col) const {
    SourceLoc l;
    l.file = m_path;
    l.line = line;
    l.col = col;
    return l;
}

void TextHeader::fail(int line, int col, const std::string& message) const { throw Error(loc(line, col), message); }

int column_of(const HeaderLine& line, std::string_view part) {
    return int(part.data() - line.text.data()) + 1;
}

std::string_view trim(std::string_view s) {
    size_t a = 0, b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
    return s.substr(a, b - a);
}

std::vector<Token> split_words(std::string_view value, int first_col) {
    std::vector<Token> out;
    size_t i = 0;
    while (i < value.size()) {
        while (i < value.size() && (value[i] == ' ' || value[i] == '\t')) ++i;
        size_t j = i;
        while (j < value.size() && value[j] != ' ' && value[j] != '\t') ++j;
        if (j > i) out.push_back({value.substr(i, j - i), first_col + int(i)});
        i = j;
    }
    return out;
}

std::vector<Token> split_vectors(std::string_view value, int first_col) {
    std::vector<Token> out;
    size_t i = 0;
    while (i < value.size()) {
        while (i < value.size() && (value[i] == ' ' || value[i] == '\t')) ++i;
        if (i >= value.size()) break;
        size_t j = i;
        if (value[i] == '(') {
            j = value.find(')', i);
            j = (j == std::string_view::npos) ? value.size() : j + 1;
        } else {
            while (j < value.size() && value[j] != ' ' && value[j] != '\t') ++j;
        }
        out.push_back({value.substr(i, j - i), first_col + int(i)});
        i = j;
    }
    return out;
}

int64_t parse_int(const TextHeader& h, int line, const Token& t, const char* what) {
    int64_t v = 0;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (b != e && *b == '+') ++b;
    auto [p, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range)
        h.fail(line, t.col, std::string(what) + " '" + std::string(t.text) + "' is out of range");
    if (ec != std::errc() || p != e)
        h.fail(line, t.col, std::string(what) + " must be an integer, got '" + std::string(t.text) + "'");
    return v;
}

double parse_double(const TextHeader& h, int line, const Token& t, const char* what) {
    // strtod (not from_chars) so that "nan", "inf" and hex floats parse as C readers do.
    std::string s(t.text);
    char* end = nullptr;
    double v = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
        h.fail(line, t.col, std::string(what) + " must be a number, got '" + s + "'");
    return v;
}

std::vector<double> parse_vector(const TextHeader& h, int line, const Token& t, size_t n, const char* what) {
    std::string_view s = t.text;
    if (s.size() < 2 || s.front() != '(' || s.back() != ')')
        h.fail(line, t.col, std::string(what) + " must look like (x,y,z), got '" + std::string(s) + "'");
    std::vector<double> out;
    size_t i = 1;
    while (i < s.size()) {
        size_t j = s.find_first_of(",)", i);
        Token part{trim(s.substr(i, j - i)), t.col + int(i)};
        out.push_back(parse_double(h, line, part, what));
        i = j + 1;
        if (s[j] == ')') break;
    }
    if (out.size() != n)
        h.fail(line, t.col, std::string(what) + " needs " + std::to_string(n) + " components, got " +
                                std::to_string(out.size()) + " in '" + std::string(s) + "'");
    return out;
}

bool parse_bool(const TextHeader& h, int line, const Token& t, const char* what) {
    std::string s = lower(t.text);
    if (s == "true" || s == "1" || s == "yes") return true;
    if (s == "false" || s == "0" || s == "no") return false;
    h.fail(line, t.col, std::string(what) + " must be True or False, got '" + std::string(t.text) + "'");
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

}  // namespace voxray::io
