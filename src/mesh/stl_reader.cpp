// STL, binary and ASCII. Both are triangle soups: corners are merged when bit-identical, and every
// triangle is kept (degenerate ones too -- the diagnostics must see them).
#include <charconv>
#include <cstring>
#include <vector>

#include "mesh_readers.h"

namespace voxray::mesh_io {

void read_stl_binary(std::string_view b, const std::string& name, const MeshReadOptions& options, MeshFile& file) {
    if (b.size() < 84)
        throw Error(at_byte(name, b.size()), "binary STL needs an 84-byte header, the file has " +
                                                 std::to_string(b.size()) + " bytes");
    uint32_t count;
    std::memcpy(&count, b.data() + 80, 4);
    const uint64_t room = (b.size() - 84) / 50;
    if (count > room)
        throw Error(at_byte(name, 80), "binary STL says " + std::to_string(count) + " triangles but the file holds " +
                                           std::to_string(room) + " (" + std::to_string(b.size()) + " bytes; " +
                                           std::to_string(84 + 50 * uint64_t(count)) + " needed)");
    if (84 + 50 * uint64_t(count) != b.size())
        file.warnings.push_back(std::to_string(b.size() - 84 - 50 * uint64_t(count)) +
                                " bytes after the last of the " + std::to_string(count) + " triangles: ignored");
    // Worst case every corner is distinct.
    check_memory(uint64_t(count) * (sizeof(Triangle) + 3 * sizeof(Vec3f) + 32), options, at_byte(name, 80),
                 std::to_string(count) + " triangles");
    TriangleMesh& mesh = file.mesh;
    mesh.triangles.reserve(count);
    VertexMerger merge(mesh);
    merge.reserve(size_t(count) / 2 + 3);
    const char* p = b.data() + 84;
    for (uint32_t t = 0; t < count; ++t, p += 50) {
        float v[9];
        std::memcpy(v, p + 12, 36);  // skip the facet normal: recomputed from the corners
        Triangle tri;
        for (int c = 0; c < 3; ++c) tri[c] = merge.add(Vec3f(v[3 * c], v[3 * c + 1], v[3 * c + 2]));
        mesh.triangles.push_back(tri);
    }
}

namespace {

// Whitespace-separated words with their line and column, for file:line:col messages.
class Tokenizer {
public:
    Tokenizer(std::string_view text, const std::string& name) : m_text(text), m_name(name) {}

    struct Token {
        std::string_view word;
        int line = 0, col = 0;
    };

    // The next word; an empty word at the end of the text.
    Token next() {
        while (m_pos < m_text.size() && std::isspace((unsigned char)m_text[m_pos])) advance();
        Token t{{}, m_line, m_col};
        size_t start = m_pos;
        while (m_pos < m_text.size() && !std::isspace((unsigned char)m_text[m_pos])) advance();
        t.word = m_text.substr(start, m_pos - start);
        return t;
    }
    Token peek() {
        Tokenizer copy = *this;
        return copy.next();
    }
    // The rest of the current line (solid names may hold spaces).
    void skip_line() {
        while (m_pos < m_text.size() && m_text[m_pos] != '\n') advance();
    }
    SourceLoc loc(const Token& t) const { return at_line(m_name, t.line, t.col); }

    void expect(std::string_view word, const char* context) {
        Token t = next();
        if (t.word != word) throw Error(loc(t), "expected '" + std::string(word) + "' " + context + ", got " + shown(t));
    }
    float number(const char* what) {
        Token t = next();
        double v = 0;
        if (!parse_number(t.word, v))
            throw Error(loc(t), std::string("expected a number (") + what + "), got " + shown(t));
        return coordinate_as_float(v, loc(t));
    }
    static std::string shown(const Token& t) {
        if (t.word.empty()) return "the end of the file";
        std::string w(t.word.substr(0, 40));
        return "'" + w + (t.word.size() > 40 ? "...'" : "'");
    }

private:
    void advance() {
        if (m_text[m_pos] == '\n') {
            ++m_line;
            m_col = 1;
        } else {
            ++m_col;
        }
        ++m_pos;
    }
    std::string_view m_text;
    const std::string& m_name;
    size_t m_pos = 0;
    int m_line = 1, m_col = 1;
};

std::string did_you_mean_suffix(std::string_view word, const std::vector<std::string>& known) {
    if (word.empty()) return "";
    std::string hint = did_you_mean(word, known);
    return hint.empty() ? "" : " (" + hint + ")";
}

}  // namespace

void read_stl_ascii(std::string_view text, const std::string& name, const MeshReadOptions& options, MeshFile& file) {
    // A facet is at least ~60 characters ("facet normal 0 0 0 outer loop vertex 0 0 0 ..."); the
    // file's size bounds what can be reserved.
    check_memory(text.size() / 60 * (sizeof(Triangle) + 3 * sizeof(Vec3f) + 32), options, at_byte(name, 0),
                 "the triangles of " + std::to_string(text.size()) + " bytes of ASCII STL");
    TriangleMesh& mesh = file.mesh;
    VertexMerger merge(mesh);
    Tokenizer tok(text, name);
    int solids = 0;
    for (;;) {
        Tokenizer::Token t = tok.next();
        if (t.word.empty()) break;
        if (t.word != "solid")
            throw Error(tok.loc(t), (solids ? "expected 'solid' or the end of the file after 'endsolid', got "
                                            : "expected 'solid' at the start of an ASCII STL, got ") +
                                        Tokenizer::shown(t));
        tok.skip_line();
        ++solids;
        for (;;) {
            t = tok.next();
            if (t.word == "endsolid") {
                tok.skip_line();
                break;
            }
            if (t.word != "facet")
                throw Error(tok.loc(t), "expected 'facet' or 'endsolid', got " + Tokenizer::shown(t) +
                                            did_you_mean_suffix(t.word, {"facet", "endsolid"}));
            tok.expect("normal", "after 'facet'");
            for (int i = 0; i < 3; ++i) tok.number("facet normal");
            tok.expect("outer", "after the facet normal");
            tok.expect("loop", "after 'outer'");
            Vec3f first{}, prev{};
            int corners = 0;
            for (;;) {
                Tokenizer::Token v = tok.next();
                if (v.word == "endloop") break;
                if (v.word != "vertex")
                    throw Error(tok.loc(v), "expected 'vertex' or 'endloop', got " + Tokenizer::shown(v) +
                                                did_you_mean_suffix(v.word, {"vertex", "endloop"}));
                Vec3f p;
                p.x = tok.number("vertex x");
                p.y = tok.number("vertex y");
                p.z = tok.number("vertex z");
                if (corners == 0) first = p;
                if (corners >= 2) {
                    check_memory(mesh.size_bytes() + sizeof(Triangle), options, tok.loc(v), "the triangles");
                    mesh.triangles.push_back({merge.add(first), merge.add(prev), merge.add(p)});
                }
                prev = p;
                ++corners;
            }
            if (corners < 3)
                throw Error(tok.loc(t), "facet has " + std::to_string(corners) + " vertices, a triangle needs 3");
            if (corners > 3)
                file.warnings.push_back("a facet at line " + std::to_string(t.line) + " has " + std::to_string(corners) +
                                        " vertices: split into " + std::to_string(corners - 2) + " triangles");
            tok.expect("endfacet", "after 'endloop'");
        }
    }
}

}  // namespace voxray::mesh_io
