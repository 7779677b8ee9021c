// NRRD header fields (http://teem.sourceforge.net/nrrd/format.html), parsed and checked one by
// one with the line/column of each, before anything is allocated. Per the spec an unknown field
// is an error (with "did you mean"); "key:=value" pairs are kept as metadata, never interpreted,
// except the two voxray writes to make its own files round-trip exactly (nrrd_writer.cpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "readers.h"

namespace voxray::io {

// Where a field was in the header.
struct FieldAt {
    int line = 0;
    int key_col = 0;
    int value_col = 0;
    std::string_view value;
    bool present() const { return line > 0; }
};

struct NrrdHeader {
    VoxelType type = VoxelType::u8;
    int dimension = 0;
    std::vector<int64_t> sizes;
    std::optional<bool> big_endian;
    Compression encoding = Compression::none;
    std::string space;             // canonical NRRD name, empty when not given
    int space_dimension = 0;
    std::vector<std::optional<Vec3d>> space_directions;  // nullopt for "none"
    std::optional<Vec3d> space_origin;
    std::vector<double> spacings;
    std::vector<PayloadPart> data_files;  // empty: attached, data starts at data_offset
    size_t data_offset = 0;
    int64_t line_skip = 0;
    int64_t byte_skip = 0;
    std::map<std::string, std::string> metadata;  // content, kinds, key:=value pairs
    std::map<std::string, FieldAt> fields;        // canonical field name -> where
};

// Reads and validates the header of `h.path()`; throws voxray::Error at the offending line:col.
NrrdHeader parse_nrrd_header(const TextHeader& h);

// NRRD's names for 3-D world spaces (canonical spelling, as voxray stores in Volume::space).
std::optional<std::string> canonical_nrrd_space(std::string_view name);

}  // namespace voxray::io
