// MetaImage (.mha attached, .mhd + data file), hand-written like the NRRD reader. Keys follow
// MetaIO (ITK): the world frame is ITK's LPS, so Volume::space is left-posterior-superior.
// TransformMatrix lists the direction of index axis i as numbers 3i..3i+2 (ITK MetaImageIO).
// MetaIO keeps unknown keys as user fields, so do we (metadata) -- except a key within edit
// distance 2 of a known one, which is almost surely a typo that would silently drop geometry.
#include <cmath>

#include "readers.h"

namespace voxray::io {
namespace {

const std::vector<std::string> kKnownKeys = {
    "Comment", "ObjectType", "ObjectSubType", "TransformType", "NDims", "Name", "ID", "ParentID",
    "CompressedData", "CompressedDataSize", "BinaryData", "BinaryDataByteOrderMSB", "ElementByteOrderMSB",
    "Color", "Position", "Offset", "Origin", "Orientation", "Rotation", "TransformMatrix", "CenterOfRotation",
    "AnatomicalOrientation", "ElementSpacing", "DimSize", "HeaderSize", "HeaderSizes", "Modality",
    "SequenceID", "ElementMin", "ElementMax", "ElementNumberOfChannels", "ElementSize", "ElementType",
    "ElementDataFile", "AcquisitionDate", "DistanceUnits", "ElementNBits"};

struct Field {
    int line = 0, col = 0;
    std::string_view value;
    std::vector<Token> words;
};

}  // namespace

Volume read_metaimage(const std::string& path, const VolumeReadOptions& options) {
    TextHeader h(path);
    std::map<std::string, Field> f;
    std::map<std::string, std::string> user;
    size_t offset = 0;
    int number = 0;
    HeaderLine line;
    bool have_data_file = false;
    std::vector<PayloadPart> list_files;
    while (h.next_line(offset, line, number)) {
        std::string_view text = trim(line.text);
        if (text.empty()) continue;
        size_t eq = text.find('=');
        if (eq == std::string_view::npos)
            h.fail(line.number, 1, "expected 'Key = Value', got '" + std::string(text.substr(0, 80)) + "'");
        std::string key(trim(text.substr(0, eq)));
        std::string_view value = trim(text.substr(eq + 1));
        int vcol = value.empty() ? column_of(line, text) + int(eq) + 1 : column_of(line, value);
        bool known = false;
        for (const auto& k : kKnownKeys) known |= (k == key);
        if (!known) {
            std::string hint = did_you_mean(key, kKnownKeys);
            for (const auto& k : kKnownKeys)
                if (edit_distance(lower(key), lower(k)) <= 2)
                    h.fail(line.number, column_of(line, text), "unknown MetaImage key '" + key + "'; " + hint);
            user[key] = std::string(value);
            continue;
        }
        for (const char* group : {"Offset", "Origin", "Position"})
            if (key == group) key = "Offset";
        for (const char* group : {"TransformMatrix", "Rotation", "Orientation"})
            if (key == group) key = "TransformMatrix";
        if (key == "ElementByteOrderMSB") key = "BinaryDataByteOrderMSB";
        if (f.count(key))
            h.fail(line.number, column_of(line, text), "'" + key + "' given twice (first on line " +
                                                           std::to_string(f[key].line) + ")");
        f[key] = Field{line.number, vcol, value, split_words(value, vcol)};
        if (key == "ElementDataFile") {
            have_data_file = true;
            if (f[key].words.size() >= 1 && f[key].words[0].text == "LIST") {
                // The remaining lines name the slab files, one per line.
                while (h.next_line(offset, line, number)) {
                    std::string_view name = trim(line.text);
                    if (name.empty()) continue;
                    PayloadPart p;
                    p.path = resolve_beside(path, name);
                    p.named_at = h.loc(line.number, column_of(line, name));
                    list_files.push_back(p);
                }
            }
            break;  // the header ends here; LOCAL data follows this line
        }
    }
    if (!have_data_file) {
        if (h.truncated()) h.fail(number, 0, "no ElementDataFile within " + std::to_string(kMaxHeaderBytes) + " bytes");
        h.fail(number, 0, "required key 'ElementDataFile' is missing (it must be the last header line)");
    }
    auto need = [&](const char* key) -> const Field& {
        auto it = f.find(key);
        if (it == f.end()) h.fail(number, 0, std::string("required key '") + key + "' is missing");
        return it->second;
    };
    auto numbers = [&](const char* key, size_t n) {
        const Field& fl = f.at(key);
        if (fl.words.size() != n)
            h.fail(fl.line, fl.col, std::string(key) + " has " + std::to_string(fl.words.size()) +
                                        " values but needs " + std::to_string(n));
        std::vector<double> v;
        for (const Token& t : fl.words) {
            double x = parse_double(h, fl.line, t, key);
            if (!std::isfinite(x)) h.fail(fl.line, t.col, std::string(key) + " must be finite");
            v.push_back(x);
        }
        return v;
    };

    if (auto it = f.find("ObjectType"); it != f.end() && lower(it->second.value) != "image")
        h.fail(it->second.line, it->second.col, "ObjectType '" + std::string(it->second.value) + "' is not Image");
    const Field& nd = need("NDims");
    int64_t ndims = parse_int(h, nd.line, {nd.value, nd.col}, "NDims");
    if (ndims != 2 && ndims != 3)
        h.fail(nd.line, nd.col, "NDims " + std::to_string(ndims) + " is not supported (3, or 2 as one slice)");
    const size_t n = size_t(ndims);
    const Field& ds = need("DimSize");
    if (ds.words.size() != n)
        h.fail(ds.line, ds.col, "DimSize has " + std::to_string(ds.words.size()) + " values but NDims is " +
                                    std::to_string(ndims));
    int64_t dims[3] = {1, 1, 1};
    for (size_t a = 0; a < n; ++a) {
        dims[a] = parse_int(h, ds.line, ds.words[a], "DimSize");
        if (dims[a] <= 0) h.fail(ds.line, ds.words[a].col, "DimSize " + std::string(ds.words[a].text) + " must be positive");
    }
    const Field& et = need("ElementType");
    auto type = parse_voxel_type(et.value);
    if (!type) {
        std::string t = lower(et.value);
        if (t == "met_double" || t == "met_long" || t == "met_ulong" || t == "met_long_long" || t == "met_ulong_long")
            h.fail(et.line, et.col, "ElementType " + std::string(et.value) + " is not supported (MET_CHAR, MET_UCHAR, "
                                    "MET_SHORT, MET_USHORT, MET_INT, MET_UINT, MET_FLOAT)");
        std::string hint = did_you_mean(et.value, {"MET_CHAR", "MET_UCHAR", "MET_SHORT", "MET_USHORT", "MET_INT",
                                                   "MET_UINT", "MET_FLOAT", "MET_DOUBLE"});
        h.fail(et.line, et.col, "unknown ElementType '" + std::string(et.value) + "'" + (hint.empty() ? "" : "; " + hint));
    }
    if (auto it = f.find("ElementNumberOfChannels"); it != f.end()) {
        int64_t ch = parse_int(h, it->second.line, {it->second.value, it->second.col}, "ElementNumberOfChannels");
        if (ch != 1)
            h.fail(it->second.line, it->second.col, "ElementNumberOfChannels " + std::to_string(ch) +
                                                        " is not supported (voxray reads scalar volumes: 1)");
    }
    if (auto it = f.find("BinaryData"); it != f.end() && !parse_bool(h, it->second.line, {it->second.value, it->second.col}, "BinaryData"))
        h.fail(it->second.line, it->second.col, "ASCII MetaImage data (BinaryData = False) is not supported");
    bool msb = false, compressed = false;
    if (auto it = f.find("BinaryDataByteOrderMSB"); it != f.end())
        msb = parse_bool(h, it->second.line, {it->second.value, it->second.col}, "BinaryDataByteOrderMSB");
    if (auto it = f.find("CompressedData"); it != f.end())
        compressed = parse_bool(h, it->second.line, {it->second.value, it->second.col}, "CompressedData");
    int64_t header_size = 0;
    if (auto it = f.find("HeaderSize"); it != f.end()) {
        header_size = parse_int(h, it->second.line, {it->second.value, it->second.col}, "HeaderSize");
        if (header_size < -1) h.fail(it->second.line, it->second.col, "HeaderSize must be -1 or more");
        if (header_size == -1 && compressed)
            h.fail(it->second.line, it->second.col, "HeaderSize = -1 cannot be used with compressed data");
    }

    GridGeometry g;
    auto spacing_key = f.count("ElementSpacing") ? "ElementSpacing" : (f.count("ElementSize") ? "ElementSize" : nullptr);
    if (spacing_key) {
        auto s = numbers(spacing_key, n);
        for (size_t a = 0; a < n; ++a) {
            if (!(s[a] > 0.0)) h.fail(f.at(spacing_key).line, f.at(spacing_key).words[a].col, std::string(spacing_key) + " must be positive");
            g.spacing[int(a)] = s[a];
        }
    }
    if (f.count("Offset")) {
        auto o = numbers("Offset", n);
        for (size_t a = 0; a < n; ++a) g.origin[int(a)] = o[a];
    }
    if (f.count("TransformMatrix")) {
        auto m = numbers("TransformMatrix", n * n);
        for (size_t c = 0; c < n; ++c)
            for (size_t r = 0; r < n; ++r) g.direction[int(c)][int(r)] = m[c * n + r];
        if (!(std::abs(glm::determinant(g.direction)) > 1e-12))
            h.fail(f.at("TransformMatrix").line, f.at("TransformMatrix").col, "TransformMatrix is singular");
    }

    const Field& df = f.at("ElementDataFile");
    VoxelType vt = *type;
    uint64_t bytes = checked_volume_bytes(dims, vt, options.memory_cap_bytes, h.loc(ds.line, ds.col));
    PayloadSpec spec;
    spec.element_size = voxel_size(vt);
    spec.swap_bytes = spec.element_size > 1 && msb != host_is_big_endian();
    spec.compression = compressed ? Compression::deflate : Compression::none;
    if (df.words.empty()) h.fail(df.line, df.col, "ElementDataFile needs LOCAL or a file name");
    if (df.words[0].text == "LOCAL") {
        PayloadPart p;
        p.path = path;
        p.named_at = h.loc(df.line, df.col);
        p.offset = offset;
        spec.parts.push_back(p);
    } else if (df.words[0].text == "LIST") {
        if (list_files.empty()) h.fail(df.line, df.col, "ElementDataFile = LIST names no files");
        spec.parts = list_files;
    } else if (df.words.size() >= 4 && df.words[0].text.find('%') != std::string_view::npos) {
        for (const std::string& name : expand_file_pattern(h, df.line, df.words)) {
            PayloadPart p;
            p.path = resolve_beside(path, name);
            p.named_at = h.loc(df.line, df.col);
            spec.parts.push_back(p);
        }
    } else {
        PayloadPart p;
        p.path = resolve_beside(path, df.value);  // a file name may contain blanks
        p.named_at = h.loc(df.line, df.col);
        std::string lp = lower(p.path);
        if (lp.size() > 3 && lp.compare(lp.size() - 3, 3, ".gz") == 0) spec.compression = Compression::deflate;
        spec.parts.push_back(p);
    }
    if (bytes % spec.parts.size() != 0)
        h.fail(df.line, df.col, std::to_string(spec.parts.size()) + " data files cannot hold equal shares of the data");
    for (PayloadPart& p : spec.parts) {
        p.byte_skip = header_size > 0 ? uint64_t(header_size) : 0;
        p.data_at_end = header_size == -1;
    }

    check_payload_fits(spec, bytes);
    Volume vol = allocate_volume(dims, vt, options, h.loc(ds.line, ds.col));
    g.dims = vol.dims();
    vol.geometry() = g;
    vol.space = "left-posterior-superior";
    vol.metadata = user;
    for (const char* key : {"AnatomicalOrientation", "Modality", "Name", "ObjectSubType"})
        if (f.count(key)) vol.metadata[key] = std::string(f.at(key).value);
    read_payload(spec, vol.bytes());
    return vol;
}

}  // namespace voxray::io
