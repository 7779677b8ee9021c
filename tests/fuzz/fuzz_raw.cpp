// libFuzzer target: the raw reader. The first 16 bytes choose the layout (dims, type, byte
// order, header bytes, gzip) so the size checks see hostile combinations; the rest is the file.
#include <cstring>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace voxray;
    if (size < 16) return 0;
    int32_t d[3];
    std::memcpy(d, data, 12);
    RawLayout l;
    l.dims = Vec3i(d[0], d[1], d[2]);
    l.type = VoxelType(data[12] % 7);
    l.big_endian = data[13] & 1;
    l.gzip = data[13] & 2;
    l.header_bytes = uint64_t(data[14]) * (data[15] & 0x80 ? 1u << 24 : 1u);
    l.spacing = Vec3d(1.0 + (data[15] & 3));
    const std::string path = fuzz::scratch_path("input.raw");
    fuzz::write_scratch(path, data + 16, size - 16);
    VolumeReadOptions options;
    options.memory_cap_bytes = fuzz::kFuzzMemoryCap;
    options.raw = l;
    fuzz::read_expecting_only_voxray_errors(path, options);
    return 0;
}
