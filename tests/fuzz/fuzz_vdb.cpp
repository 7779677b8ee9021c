// libFuzzer target: the OpenVDB reader on arbitrary bytes (seeds: tests/data/malformed-vdb).
// The reader checks the file's outer structure itself (src/volume/io/vdb_header.cpp) before
// libopenvdb sees it; what remains is OpenVDB's own tree reader.
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    voxray::fuzz::fuzz_file("input.vdb", data, size);
    return 0;
}
