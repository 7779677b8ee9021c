#include "nrrd_header.h"

#include <cmath>

namespace voxray::io {
namespace {

struct Alias { const char* name; const char* canonical; };
const Alias kFields[] = {
    {"type", "type"}, {"dimension", "dimension"}, {"sizes", "sizes"}, {"endian", "endian"},
    {"encoding", "encoding"}, {"content", "content"}, {"space", "space"},
    {"space dimension", "space dimension"}, {"space directions", "space directions"},
    {"space origin", "space origin"}, {"space units", "space units"}, {"spacings", "spacings"},
    {"thicknesses", "thicknesses"}, {"axis mins", "axis mins"}, {"axismins", "axis mins"},
    {"axis maxs", "axis maxs"}, {"axismaxs", "axis maxs"}, {"centers", "centers"},
    {"centerings", "centers"}, {"kinds", "kinds"}, {"labels", "labels"}, {"units", "units"},
    {"min", "min"}, {"max", "max"}, {"old min", "old min"}, {"oldmin", "old min"},
    {"old max", "old max"}, {"oldmax", "old max"}, {"data file", "data file"},
    {"datafile", "data file"}, {"line skip", "line skip"}, {"lineskip", "line skip"},
    {"byte skip", "byte skip"}, {"byteskip", "byte skip"}, {"number", "number"},
    {"block size", "block size"}, {"blocksize", "block size"}, {"sample units", "sample units"},
    {"sampleunits", "sample units"}, {"measurement frame", "measurement frame"},
};

const char* const kUnsupportedTypes[] = {
    "double", "float64", "longlong", "long long", "long long int", "signed long long",
    "signed long long int", "int64", "int64_t", "ulonglong", "unsigned long long",
    "unsigned long long int", "uint64", "uint64_t", "block"};
const std::vector<std::string> kTypeNames = {
    "int8", "uint8", "uchar", "signed char", "unsigned char", "int16", "uint16", "short", "ushort",
    "unsigned short", "int32", "uint32", "int", "uint", "unsigned int", "float", "double"};

std::optional<Vec3d> parse_direction(const TextHeader& h, int line, const Token& t, int n) {
    if (t.text == "none") return std::nullopt;
    auto v = parse_vector(h, line, t, size_t(n), "space direction");
    return Vec3d(v[0], v[1], v[2]);
}

void parse_encoding(const TextHeader& h, const FieldAt& f, NrrdHeader& hdr) {
    std::string e = lower(trim(f.value));
    if (e == "raw") { hdr.encoding = Compression::none; return; }
    if (e == "gzip" || e == "gz") { hdr.encoding = Compression::deflate; return; }
    if (e == "ascii" || e == "text" || e == "txt" || e == "hex" || e == "bzip2" || e == "bz2" || e == "zrl")
        h.fail(f.line, f.value_col, "encoding '" + e + "' is not supported (voxray reads raw and gzip)");
    std::string hint = did_you_mean(e, {"raw", "gzip", "gz", "ascii", "hex", "bzip2"});
    h.fail(f.line, f.value_col, "unknown encoding '" + std::string(f.value) + "'" + (hint.empty() ? "" : "; " + hint));
}

void parse_type(const TextHeader& h, const FieldAt& f, NrrdHeader& hdr) {
    std::string t = lower(trim(f.value));
    if (auto vt = parse_voxel_type(t)) { hdr.type = *vt; return; }
    for (const char* u : kUnsupportedTypes)
        if (t == u)
            h.fail(f.line, f.value_col, "type '" + t + "' is not supported (voxray keeps int8, uint8, int16, "
                                        "uint16, int32, uint32 and float voxels)");
    std::string hint = did_you_mean(t, kTypeNames);
    h.fail(f.line, f.value_col, "unknown type '" + std::string(f.value) + "'" + (hint.empty() ? "" : "; " + hint));
}

// Per-axis fields must have one entry per axis.
std::vector<Token> axis_words(const TextHeader& h, const FieldAt& f, const char* name, int dimension) {
    auto words = split_words(f.value, f.value_col);
    if (int(words.size()) != dimension)
        h.fail(f.line, f.value_col, std::string(name) + " has " + std::to_string(words.size()) +
                                        " entries but dimension is " + std::to_string(dimension));
    return words;
}

}  // namespace

std::optional<std::string> canonical_nrrd_space(std::string_view name) {
    std::string s = lower(name);
    if (s == "right-anterior-superior" || s == "ras") return "right-anterior-superior";
    if (s == "left-anterior-superior" || s == "las") return "left-anterior-superior";
    if (s == "left-posterior-superior" || s == "lps") return "left-posterior-superior";
    if (s == "scanner-xyz") return "scanner-xyz";
    if (s == "3d-right-handed") return "3D-right-handed";
    if (s == "3d-left-handed") return "3D-left-handed";
    return std::nullopt;
}

NrrdHeader parse_nrrd_header(const TextHeader& h) {
    NrrdHeader hdr;
    size_t offset = 0;
    int number = 0;
    HeaderLine line;
    if (!h.next_line(offset, line, number) || line.text.size() != 8 || line.text.substr(0, 7) != "NRRD000" ||
        line.text[7] < '1' || line.text[7] > '5')
        h.fail(1, 1, "not a NRRD file: the first line must be NRRD0001 ... NRRD0005");
    std::vector<std::string> known;
    for (const auto& a : kFields) known.emplace_back(a.name);
    bool list_mode = false, ended = false;
    FieldAt list_at;
    while (h.next_line(offset, line, number)) {
        if (line.text.empty()) { ended = true; break; }
        if (line.text[0] == '#') continue;
        if (list_mode) {
            PayloadPart p;
            p.path = resolve_beside(h.path(), trim(line.text));
            p.named_at = h.loc(line.number, 1);
            hdr.data_files.push_back(p);
            continue;
        }
        size_t colon = line.text.find(':');
        if (colon == std::string_view::npos || colon == 0)
            h.fail(line.number, 1, "expected 'field: value' or 'key:=value', got '" + std::string(line.text) + "'");
        if (colon + 1 < line.text.size() && line.text[colon + 1] == '=') {
            hdr.metadata[std::string(line.text.substr(0, colon))] = std::string(line.text.substr(colon + 2));
            continue;
        }
        std::string key = lower(trim(line.text.substr(0, colon)));
        const char* canonical = nullptr;
        for (const auto& a : kFields)
            if (key == a.name) canonical = a.canonical;
        if (!canonical) {
            std::string hint = did_you_mean(key, known);
            h.fail(line.number, 1, "unknown NRRD field '" + key + "'" + (hint.empty() ? "" : "; " + hint));
        }
        std::string_view value = trim(line.text.substr(colon + 1));
        FieldAt at{line.number, 1, value.empty() ? int(colon) + 2 : column_of(line, value), value};
        auto [it, fresh] = hdr.fields.emplace(canonical, at);
        if (!fresh)
            h.fail(line.number, 1, "field '" + std::string(canonical) + "' given twice (first on line " +
                                       std::to_string(it->second.line) + ")");
        if (std::string(canonical) == "data file" && (value == "LIST" || value.substr(0, 5) == "LIST ")) {
            list_mode = true;
            list_at = at;
        }
    }
    hdr.data_offset = ended ? offset : h.bytes().size();
    if (!ended && h.truncated())
        h.fail(number, 0, "no end of header within " + std::to_string(kMaxHeaderBytes) + " bytes");

    auto field = [&](const char* name) -> const FieldAt* {
        auto it = hdr.fields.find(name);
        return it == hdr.fields.end() ? nullptr : &it->second;
    };
    auto need = [&](const char* name) -> const FieldAt& {
        if (const FieldAt* f = field(name)) return *f;
        h.fail(number, 0, std::string("required field '") + name + "' is missing");
    };

    parse_type(h, need("type"), hdr);
    const FieldAt& dim = need("dimension");
    hdr.dimension = int(parse_int(h, dim.line, {dim.value, dim.value_col}, "dimension"));
    if (hdr.dimension != 3 && hdr.dimension != 2)
        h.fail(dim.line, dim.value_col, "dimension " + std::string(dim.value) +
                                            " is not supported (voxray reads 3-D volumes, and 2-D as one slice)");
    const FieldAt& sz = need("sizes");
    for (const Token& t : axis_words(h, sz, "sizes", hdr.dimension)) {
        int64_t s = parse_int(h, sz.line, t, "size");
        if (s <= 0) h.fail(sz.line, t.col, "size " + std::string(t.text) + " must be positive");
        hdr.sizes.push_back(s);
    }
    parse_encoding(h, need("encoding"), hdr);
    if (const FieldAt* f = field("endian")) {
        std::string e = lower(trim(f->value));
        if (e != "little" && e != "big")
            h.fail(f->line, f->value_col, "endian must be 'little' or 'big', got '" + std::string(f->value) + "'");
        hdr.big_endian = (e == "big");
    } else if (voxel_size(hdr.type) > 1) {
        h.fail(sz.line, 0, std::string("field 'endian' is required for ") + voxel_type_name(hdr.type) + " data");
    }

    if (const FieldAt* f = field("space")) {
        auto s = canonical_nrrd_space(f->value);
        if (!s)
            h.fail(f->line, f->value_col, "space '" + std::string(f->value) + "' is not a 3-D NRRD space " +
                   "(right-anterior-superior, left-anterior-superior, left-posterior-superior, scanner-xyz, "
                   "3D-right-handed, 3D-left-handed)");
        hdr.space = *s;
        hdr.space_dimension = 3;
    }
    if (const FieldAt* f = field("space dimension")) {
        int64_t n = parse_int(h, f->line, {f->value, f->value_col}, "space dimension");
        if (n != 3) h.fail(f->line, f->value_col, "space dimension " + std::to_string(n) + " is not supported (3 only)");
        if (field("space")) h.fail(f->line, 1, "give 'space' or 'space dimension', not both");
        hdr.space_dimension = 3;
    }
    if (const FieldAt* f = field("space directions")) {
        if (!hdr.space_dimension) h.fail(f->line, 1, "'space directions' needs 'space' or 'space dimension' first");
        auto groups = split_vectors(f->value, f->value_col);
        if (int(groups.size()) != hdr.dimension)
            h.fail(f->line, f->value_col, "space directions has " + std::to_string(groups.size()) +
                                              " vectors but dimension is " + std::to_string(hdr.dimension));
        for (const Token& t : groups) {
            auto d = parse_direction(h, f->line, t, hdr.space_dimension);
            if (!d) h.fail(f->line, t.col, "every axis of a volume must have a space direction, got 'none'");
            double len = glm::length(*d);
            if (!std::isfinite(len) || len <= 0.0)
                h.fail(f->line, t.col, "space direction " + std::string(t.text) + " must be a finite non-zero vector");
            hdr.space_directions.push_back(d);
        }
    }
    if (const FieldAt* f = field("space origin")) {
        auto groups = split_vectors(f->value, f->value_col);
        if (groups.size() != 1) h.fail(f->line, f->value_col, "space origin must be one vector like (x,y,z)");
        auto v = parse_vector(h, f->line, groups[0], 3, "space origin");
        for (double c : v)
            if (!std::isfinite(c)) h.fail(f->line, f->value_col, "space origin must be finite");
        hdr.space_origin = Vec3d(v[0], v[1], v[2]);
    }
    if (const FieldAt* f = field("spacings")) {
        if (field("space directions")) h.fail(f->line, 1, "give 'spacings' or 'space directions', not both");
        for (const Token& t : axis_words(h, *f, "spacings", hdr.dimension)) {
            double s = parse_double(h, f->line, t, "spacing");
            if (std::isnan(s)) s = 1.0;  // NRRD: NaN means "not known"
            if (!std::isfinite(s) || s <= 0.0) h.fail(f->line, t.col, "spacing " + std::string(t.text) + " must be positive");
            hdr.spacings.push_back(s);
        }
    }
    if (const FieldAt* f = field("kinds")) {
        for (const Token& t : axis_words(h, *f, "kinds", hdr.dimension)) {
            std::string k = lower(t.text);
            if (k != "domain" && k != "space" && k != "time" && k != "none" && k != "???")
                h.fail(f->line, t.col, "kind '" + std::string(t.text) + "' is not a scalar axis (voxray reads "
                                       "scalar volumes: domain, space, time, none)");
        }
        hdr.metadata["kinds"] = std::string(f->value);
    }
    for (const char* name : {"thicknesses", "axis mins", "axis maxs", "centers"})
        if (const FieldAt* f = field(name)) axis_words(h, *f, name, hdr.dimension);
    if (const FieldAt* f = field("content")) hdr.metadata["content"] = std::string(f->value);
    if (const FieldAt* f = field("line skip")) {
        hdr.line_skip = parse_int(h, f->line, {f->value, f->value_col}, "line skip");
        if (hdr.line_skip < 0) h.fail(f->line, f->value_col, "line skip must not be negative");
    }
    if (const FieldAt* f = field("byte skip")) {
        hdr.byte_skip = parse_int(h, f->line, {f->value, f->value_col}, "byte skip");
        if (hdr.byte_skip < -1) h.fail(f->line, f->value_col, "byte skip must be -1 or more");
        if (hdr.byte_skip == -1 && hdr.encoding != Compression::none)
            h.fail(f->line, f->value_col, "byte skip -1 (data at the end) needs raw encoding");
    }
    if (const FieldAt* f = field("data file")) {
        auto words = split_words(f->value, f->value_col);
        if (words.empty()) h.fail(f->line, f->value_col, "data file needs a file name");
        if (list_mode) {
            if (hdr.data_files.empty()) h.fail(list_at.line, list_at.value_col, "data file LIST names no files");
        } else if (words.size() == 1) {
            PayloadPart p;
            p.path = resolve_beside(h.path(), words[0].text);
            p.named_at = h.loc(f->line, words[0].col);
            hdr.data_files.push_back(p);
        } else {
            for (const std::string& name : expand_file_pattern(h, f->line, words)) {
                PayloadPart p;
                p.path = resolve_beside(h.path(), name);
                p.named_at = h.loc(f->line, words[0].col);
                hdr.data_files.push_back(p);
            }
        }
    }
    return hdr;
}

}  // namespace voxray::io
