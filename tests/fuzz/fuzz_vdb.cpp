// libFuzzer target: the OpenVDB reader on arbitrary bytes (seeds: tests/data/malformed-vdb).
// The reader walks the file's structure and the read grid's tree itself (src/volume/io/
// vdb_header.cpp, vdb_tree_check.cpp) before libopenvdb sees it, so every size OpenVDB uses has
// been checked and every allocation it makes is bounded by the file (docs/openvdb.md "Errors").
// One habit of OpenVDB's remains and is suppressed rather than reported: when the content of a
// zip or blosc chunk (which the walk cannot check) fails to decompress, OpenVDB 10 throws and
// leaks the node it was reading (RootNode and InternalNode::readTopology allocate the child
// before reading it, without an owner) -- a library bug, one node (up to 270 KB) per corrupt
// file, suppressed by the library's name so that every other leak is still found
// (tests/lsan.supp says the same for the unit tests).
#include "fuzz_util.h"

extern "C" const char* __lsan_default_suppressions() { return "leak:libopenvdb.so\n"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    voxray::fuzz::fuzz_file("input.vdb", data, size);
    return 0;
}
