// Reading a volume's payload into its preallocated buffer: raw or gzip/zlib, from one file or a
// list of slab files, with every size checked against the file before a byte is read. Also the
// one size check every reader calls before allocating (dims x type size vs. overflow and cap).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "voxray/core/error.h"
#include "voxray/volume/voxel_type.h"

namespace voxray::io {

// Bytes of a dims[0] x dims[1] x dims[2] volume of `type`. Throws at `loc` when a size is not
// positive or above INT32_MAX, when the product overflows, or when it exceeds memory_cap.
uint64_t checked_volume_bytes(const int64_t dims[3], VoxelType type, uint64_t memory_cap,
                              const SourceLoc& loc);

enum class Compression {
    none,
    deflate,    // gzip or zlib stream (zlib detects which); concatenated gzip members are fine
    automatic,  // deflate when the data starts with the gzip magic, else none
};

// One file holding a share of the payload (NRRD/MetaImage data file lists hold one slab each).
struct PayloadPart {
    std::string path;
    SourceLoc named_at;          // where the header named this file, for "does not exist"
    uint64_t offset = 0;         // where the part starts (after an attached header)
    uint64_t line_skip = 0;      // lines to skip in the file first (NRRD "line skip")
    uint64_t byte_skip = 0;      // then bytes to skip in the file (raw) or decoded stream (deflate)
    bool data_at_end = false;    // NRRD "byte skip: -1", MetaImage "HeaderSize = -1" (raw only)
};

struct PayloadSpec {
    std::vector<PayloadPart> parts;  // each fills out.size() / parts.size() bytes, in order
    Compression compression = Compression::none;
    size_t element_size = 1;
    bool swap_bytes = false;         // file endianness differs from the host
    bool allow_trailing = true;      // uncompressed: bytes after the payload are not an error
};

// Checks, before the volume is allocated, that the files can hold `bytes`: every file exists,
// uncompressed files are long enough, and compressed ones are not so small that even deflate's
// best ratio (1032:1) could not give `bytes`. Throws like read_payload.
void check_payload_fits(const PayloadSpec& spec, uint64_t bytes);

// Fills `out` exactly or throws voxray::Error naming the file and byte offset: missing file,
// truncated data, corrupt or too short/too long compressed stream.
void read_payload(const PayloadSpec& spec, std::span<std::byte> out);

// Reverses the bytes of each element of `element_size` (2 or 4) in place.
void swap_bytes(std::span<std::byte> data, size_t element_size);

bool host_is_big_endian();
bool has_gzip_magic(const std::string& path);
uint64_t file_size_or_throw(const std::string& path, const SourceLoc& named_at);

}  // namespace voxray::io
