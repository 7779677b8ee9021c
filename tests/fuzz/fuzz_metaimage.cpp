// libFuzzer target: the metaimage reader on arbitrary bytes (seeds: tests/data/malformed + make_seeds.py).
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    voxray::fuzz::fuzz_file("input.mha", data, size);
    return 0;
}
