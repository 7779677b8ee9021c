// PLY, ASCII and binary (little and big endian), written by hand. The header lists elements in
// file order; "vertex" (x, y, z, and its scalar properties as MeshFile::vertex_scalars) and
// "face" (a list named vertex_indices or vertex_index) are read, every other element and
// property is skipped by its declared type. Polygons are split
// into fans. Each element count is checked against the bytes left before anything is reserved.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "mesh_readers.h"

namespace voxray::mesh_io {
namespace {

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::f32;
    bool is_list = false;
    PlyType count_type = PlyType::u8;
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
    int line = 0;
};

int type_size(PlyType t) {
    switch (t) {
        case PlyType::i8: case PlyType::u8: return 1;
        case PlyType::i16: case PlyType::u16: return 2;
        case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
        case PlyType::f64: return 8;
    }
    return 1;
}

bool parse_type(std::string_view s, PlyType& t) {
    struct Name { const char* a; const char* b; PlyType t; };
    static const Name names[] = {{"char", "int8", PlyType::i8},     {"uchar", "uint8", PlyType::u8},
                                 {"short", "int16", PlyType::i16},  {"ushort", "uint16", PlyType::u16},
                                 {"int", "int32", PlyType::i32},    {"uint", "uint32", PlyType::u32},
                                 {"float", "float32", PlyType::f32}, {"double", "float64", PlyType::f64}};
    for (const Name& n : names)
        if (s == n.a || s == n.b) {
            t = n.t;
            return true;
        }
    return false;
}

const std::vector<std::string> kTypeNames = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                             "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> w;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
        if (j > i) w.push_back(line.substr(i, j - i));
        i = j;
    }
    return w;
}

enum class Encoding { ascii, little, big };

struct Header {
    Encoding encoding = Encoding::ascii;
    std::vector<PlyElement> elements;
    size_t body = 0;  // offset of the first byte after end_header
    int body_line = 0;
};

Header parse_header(std::string_view b, const std::string& name) {
    Header h;
    size_t pos = 0;
    int line_no = 0;
    bool have_format = false;
    for (;;) {
        if (pos >= b.size()) throw Error(at_line(name, line_no), "PLY header has no 'end_header' line");
        size_t end = b.find('\n', pos);
        if (end == std::string_view::npos) end = b.size();
        std::string_view line = b.substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        auto w = split_words(line);
        if (line_no == 1) continue;  // "ply", checked by the caller
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        auto here = [&](size_t word) {
            return at_line(name, line_no, word < w.size() ? int(w[word].data() - line.data()) + 1 : 0);
        };
        if (w[0] == "end_header") {
            h.body = std::min(pos, b.size());
            h.body_line = line_no + 1;
            break;
        }
        if (w[0] == "format") {
            if (w.size() < 2) throw Error(here(0), "'format' needs ascii, binary_little_endian or binary_big_endian");
            if (w[1] == "ascii") h.encoding = Encoding::ascii;
            else if (w[1] == "binary_little_endian") h.encoding = Encoding::little;
            else if (w[1] == "binary_big_endian") h.encoding = Encoding::big;
            else {
                std::string hint = did_you_mean(w[1], {"ascii", "binary_little_endian", "binary_big_endian"});
                throw Error(here(1), "unknown PLY format '" + std::string(w[1]) +
                                         "' (ascii, binary_little_endian or binary_big_endian)" +
                                         (hint.empty() ? "" : "; " + hint));
            }
            // The only PLY version there is; a reader that guessed at another would read nonsense.
            if (w.size() < 3) throw Error(here(0), "'format " + std::string(w[1]) + "' needs the version, 1.0");
            if (w[2] != "1.0" && w[2] != "1")
                throw Error(here(2), "PLY version '" + std::string(w[2]) + "' is not read: 1.0 is the only PLY version");
            have_format = true;
        } else if (w[0] == "element") {
            if (w.size() != 3) throw Error(here(0), "expected 'element NAME COUNT'");
            PlyElement e;
            e.name = std::string(w[1]);
            e.line = line_no;
            auto [p, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
            if (ec != std::errc() || p != w[2].data() + w[2].size())
                throw Error(here(2), "element count '" + std::string(w[2]) + "' is not a non-negative integer");
            h.elements.push_back(std::move(e));
        } else if (w[0] == "property") {
            if (h.elements.empty()) throw Error(here(0), "'property' before any 'element'");
            PlyProperty p;
            size_t k = 1;
            if (w.size() >= 2 && w[1] == "list") {
                if (w.size() != 5) throw Error(here(0), "expected 'property list COUNT_TYPE INDEX_TYPE NAME'");
                p.is_list = true;
                if (!parse_type(w[2], p.count_type))
                    throw Error(here(2), "unknown PLY type '" + std::string(w[2]) + "' " + did_you_mean(w[2], kTypeNames));
                if (p.count_type == PlyType::f32 || p.count_type == PlyType::f64)
                    throw Error(here(2), "a list count must have an integer type, not '" + std::string(w[2]) + "'");
                k = 3;
            } else if (w.size() != 3) {
                throw Error(here(0), "expected 'property TYPE NAME'");
            }
            if (!parse_type(w[k], p.type))
                throw Error(here(k), "unknown PLY type '" + std::string(w[k]) + "' " + did_you_mean(w[k], kTypeNames));
            p.name = std::string(w[k + 1]);
            h.elements.back().properties.push_back(std::move(p));
        } else {
            std::string hint = did_you_mean(w[0], {"format", "element", "property", "comment", "obj_info", "end_header"});
            throw Error(here(0), "unknown PLY header keyword '" + std::string(w[0]) + "'" + (hint.empty() ? "" : "; " + hint));
        }
    }
    if (!have_format) throw Error(at_line(name, 2), "PLY header has no 'format' line");
    return h;
}

// Values one at a time from the body, ASCII or binary, with their position for messages.
class BodyReader {
public:
    BodyReader(std::string_view b, const Header& h, const std::string& name)
        : m_b(b), m_pos(h.body), m_enc(h.encoding), m_name(name), m_line(h.body_line), m_line_start(h.body) {}

    double value(PlyType t) {
        if (m_enc == Encoding::ascii) return ascii_value(t);
        const int n = type_size(t);
        if (m_b.size() - m_pos < size_t(n))
            throw Error(at_byte(m_name, m_pos), "PLY data ends early (truncated file?)");
        unsigned char raw[8];
        std::memcpy(raw, m_b.data() + m_pos, size_t(n));
        if ((m_enc == Encoding::big) != (std::endian::native == std::endian::big))
            std::reverse(raw, raw + n);
        m_pos += size_t(n);
        switch (t) {
            case PlyType::i8: return double(int8_t(raw[0]));
            case PlyType::u8: return double(raw[0]);
            case PlyType::i16: { int16_t v; std::memcpy(&v, raw, 2); return v; }
            case PlyType::u16: { uint16_t v; std::memcpy(&v, raw, 2); return v; }
            case PlyType::i32: { int32_t v; std::memcpy(&v, raw, 4); return v; }
            case PlyType::u32: { uint32_t v; std::memcpy(&v, raw, 4); return v; }
            case PlyType::f32: { float v; std::memcpy(&v, raw, 4); return v; }
            case PlyType::f64: { double v; std::memcpy(&v, raw, 8); return v; }
        }
        return 0;
    }
    // Where the value about to be read starts (ASCII: after leading blanks); cheap to take, turned
    // into a SourceLoc only for a message.
    struct Mark {
        size_t pos;
        int line;
        size_t line_start;
    };
    Mark mark() {
        if (m_enc == Encoding::ascii) skip_space();
        return {m_pos, m_line, m_line_start};
    }
    SourceLoc loc(const Mark& m) const {
        if (m_enc != Encoding::ascii) return at_byte(m_name, m.pos);
        return at_line(m_name, m.line, int(m.pos - m.line_start) + 1);
    }
    SourceLoc loc() { return loc(mark()); }
    uint64_t remaining() const { return m_b.size() - m_pos; }

private:
    void skip_space() {
        while (m_pos < m_b.size() && std::isspace((unsigned char)m_b[m_pos])) {
            if (m_b[m_pos] == '\n') {
                ++m_line;
                m_line_start = m_pos + 1;
            }
            ++m_pos;
        }
    }
    double ascii_value(PlyType t) {
        const Mark at = mark();
        size_t start = m_pos;
        while (m_pos < m_b.size() && !std::isspace((unsigned char)m_b[m_pos])) ++m_pos;
        std::string_view w = m_b.substr(start, m_pos - start);
        if (w.empty()) throw Error(loc(at), "PLY data ends early: expected a value");
        double v = 0;
        if (!parse_number(w, v)) throw Error(loc(at), "expected a number, got '" + std::string(w.substr(0, 40)) + "'");
        if (t != PlyType::f32 && t != PlyType::f64 && v != std::floor(v))
            throw Error(loc(at), "expected an integer, got '" + std::string(w.substr(0, 40)) + "'");
        return v;
    }

    std::string_view m_b;
    size_t m_pos;
    Encoding m_enc;
    const std::string& m_name;
    int m_line;
    size_t m_line_start;
};

// A value read as double, for messages: whole numbers exactly, others (or huge ones) as %g.
std::string number_text(double v) {
    if (std::fabs(v) < 9e15 && v == std::floor(v)) return std::to_string((long long)v);
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

// A vertex property that is a per-vertex scalar field ("deviation", "quality", "scalar_*"):
// not a coordinate, normal or texture coordinate, and not 8 bits (colours are uchar).
bool is_vertex_scalar(const PlyProperty& p) {
    static const char* const not_scalars[] = {"x", "y", "z", "nx", "ny", "nz", "u", "v", "s", "t", "texture_u", "texture_v"};
    if (p.is_list || p.type == PlyType::u8 || p.type == PlyType::i8) return false;
    return std::none_of(std::begin(not_scalars), std::end(not_scalars), [&](const char* n) { return p.name == n; });
}

// The fewest bytes one element can take: fixed-size properties, and lists with no entries.
uint64_t min_element_bytes(const PlyElement& e, Encoding enc) {
    uint64_t n = 0;
    for (const PlyProperty& p : e.properties)
        n += enc == Encoding::ascii ? 2 : uint64_t(type_size(p.is_list ? p.count_type : p.type));
    return n;
}

}  // namespace

void read_ply(std::string_view b, const std::string& name, const MeshReadOptions& options, MeshFile& file) {
    const Header h = parse_header(b, name);
    // Every element must fit in what follows the header, before anything is reserved.
    {
        uint64_t need = 0;
        for (const PlyElement& e : h.elements) {
            const uint64_t each = min_element_bytes(e, h.encoding);
            const uint64_t avail = b.size() - h.body;
            // ASCII: the last value needs no separator after it.
            if (each && (e.count > (avail + 1) / each || need + e.count * each > avail + 1))
                throw Error(at_line(name, e.line), "PLY says " + std::to_string(e.count) + " " + e.name + " elements (at least " +
                                                       std::to_string(each) + " bytes each) but only " +
                                                       std::to_string(avail) + " bytes follow the header");
            need += e.count * each;
        }
    }
    TriangleMesh& mesh = file.mesh;
    VertexMerger merge(mesh);
    std::vector<uint32_t> vertex_map;  // PLY vertex index -> merged position
    bool have_vertices = false, have_faces = false;
    size_t short_faces = 0;
    BodyReader in(b, h, name);
    for (const PlyElement& e : h.elements) {
        if (e.name == "vertex") {
            int axis[3] = {-1, -1, -1};
            for (size_t i = 0; i < e.properties.size(); ++i)
                for (int a = 0; a < 3; ++a)
                    if (e.properties[i].name == std::string(1, char('x' + a)) && !e.properties[i].is_list) axis[a] = int(i);
            if (axis[0] < 0 || axis[1] < 0 || axis[2] < 0)
                throw Error(at_line(name, e.line), "PLY vertex element needs properties x, y and z");
            if (e.count > std::numeric_limits<uint32_t>::max())
                throw Error(at_line(name, e.line), "more than 2^32 vertices");
            const uint64_t scalar_count = uint64_t(std::count_if(e.properties.begin(), e.properties.end(), is_vertex_scalar));
            check_memory(e.count * (sizeof(uint32_t) + sizeof(Vec3f) + 32 + sizeof(float) * scalar_count), options,
                         at_line(name, e.line), std::to_string(e.count) + " vertices");
            vertex_map.reserve(size_t(e.count));
            merge.reserve(size_t(e.count));
            have_vertices = true;
            // Scalars follow the merge: a value is kept for each new merged position only.
            std::vector<int> scalar_of(e.properties.size(), -1);
            const size_t first_scalar = file.vertex_scalars.size();
            for (size_t i = 0; i < e.properties.size(); ++i)
                if (is_vertex_scalar(e.properties[i])) {
                    scalar_of[i] = int(file.vertex_scalars.size());
                    file.vertex_scalars.push_back({e.properties[i].name, {}});
                }
            std::vector<float> row(file.vertex_scalars.size() - first_scalar);
            std::vector<size_t> disagreements(row.size(), 0);
            for (uint64_t v = 0; v < e.count; ++v) {
                Vec3f p{};
                for (size_t i = 0; i < e.properties.size(); ++i) {
                    const PlyProperty& prop = e.properties[i];
                    if (prop.is_list) {
                        SourceLoc at = in.loc();
                        double n = in.value(prop.count_type);
                        if (!(n >= 0 && n <= double(in.remaining()))) throw Error(at, "list length " + number_text(n) + " does not fit the file");
                        for (uint64_t k = 0; k < uint64_t(n); ++k) in.value(prop.type);
                        continue;
                    }
                    const auto at = in.mark();
                    const double x = in.value(prop.type);
                    if (scalar_of[i] >= 0) row[size_t(scalar_of[i]) - first_scalar] = float(x);
                    for (int a = 0; a < 3; ++a)
                        if (int(i) == axis[a])
                            p[a] = std::fabs(x) <= double(std::numeric_limits<float>::max()) ? float(x)
                                                                                             : coordinate_as_float(x, in.loc(at));
                }
                const uint32_t merged = merge.add(p);
                vertex_map.push_back(merged);
                for (size_t k = 0; k < row.size(); ++k) {
                    std::vector<float>& values = file.vertex_scalars[first_scalar + k].values;
                    if (merged >= values.size()) {
                        // A second vertex element (rare, legal) has positions this one has no value for.
                        values.resize(merged, std::numeric_limits<float>::quiet_NaN());
                        values.push_back(row[k]);
                    } else if (values[merged] != row[k] && !(std::isnan(values[merged]) && std::isnan(row[k])))
                        ++disagreements[k];
                }
            }
            for (size_t k = 0; k < row.size(); ++k)
                if (disagreements[k])
                    file.warnings.push_back(std::to_string(disagreements[k]) + " merged vertices disagree on '" +
                                            file.vertex_scalars[first_scalar + k].name + "': the first value is kept");
        } else if (e.name == "face") {
            int list = -1;
            for (size_t i = 0; i < e.properties.size(); ++i)
                if (e.properties[i].is_list &&
                    (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
                    list = int(i);
            if (list < 0) throw Error(at_line(name, e.line), "PLY face element needs a list property 'vertex_indices'");
            if (!have_vertices) throw Error(at_line(name, e.line), "PLY face element comes before the vertex element");
            check_memory(mesh.size_bytes() + vertex_map.size() * 4 + e.count * sizeof(Triangle), options,
                         at_line(name, e.line), std::to_string(e.count) + " faces");
            mesh.triangles.reserve(size_t(e.count));
            have_faces = true;
            std::vector<uint32_t> poly;
            for (uint64_t f = 0; f < e.count; ++f) {
                for (size_t i = 0; i < e.properties.size(); ++i) {
                    const PlyProperty& prop = e.properties[i];
                    if (!prop.is_list) {
                        in.value(prop.type);
                        continue;
                    }
                    const auto at = in.mark();
                    double n = in.value(prop.count_type);
                    if (!(n >= 0 && n <= double(in.remaining())))
                        throw Error(in.loc(at), "face " + std::to_string(f) + " has " + number_text(n) +
                                            " corners, more than the file can hold");
                    poly.clear();
                    for (uint64_t k = 0; k < uint64_t(n); ++k) {
                        const auto vat = in.mark();
                        double idx = in.value(prop.type);
                        if (int(i) != list) continue;
                        if (!(idx >= 0 && idx < double(vertex_map.size())))
                            throw Error(in.loc(vat), "face " + std::to_string(f) + " refers to vertex " +
                                                 number_text(idx) + ", but there are only " +
                                                 std::to_string(vertex_map.size()) + " vertices");
                        poly.push_back(vertex_map[size_t(idx)]);
                    }
                    if (int(i) != list) continue;
                    if (poly.size() < 3) {
                        ++short_faces;
                        continue;
                    }
                    for (size_t k = 2; k < poly.size(); ++k) {
                        if (mesh.triangles.size() == mesh.triangles.capacity())
                            check_memory(mesh.size_bytes() * 2, options, in.loc(at), "the faces' triangles");
                        mesh.triangles.push_back({poly[0], poly[k - 1], poly[k]});
                    }
                }
            }
        } else if (!e.properties.empty()) {
            for (uint64_t k = 0; k < e.count; ++k)
                for (const PlyProperty& prop : e.properties) {
                    if (!prop.is_list) {
                        in.value(prop.type);
                        continue;
                    }
                    SourceLoc at = in.loc();
                    double n = in.value(prop.count_type);
                    if (!(n >= 0 && n <= double(in.remaining()))) throw Error(at, "list length does not fit the file");
                    for (uint64_t j = 0; j < uint64_t(n); ++j) in.value(prop.type);
                }
        }
    }
    for (VertexScalar& s : file.vertex_scalars) s.values.resize(mesh.positions.size(), std::numeric_limits<float>::quiet_NaN());
    if (!have_faces) file.warnings.push_back("PLY file has no face element: a point cloud, no triangles");
    if (short_faces) file.warnings.push_back(std::to_string(short_faces) + " faces with fewer than 3 corners: dropped");
}

}  // namespace voxray::mesh_io
