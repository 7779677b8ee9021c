// libFuzzer target: the DICOM reader (GDCM underneath) on arbitrary bytes, as one file named
// .dcm (seeds: tests/data/malformed-dicom, valid slices from make_seeds.py).
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    voxray::fuzz::fuzz_file("input.dcm", data, size);
    return 0;
}
