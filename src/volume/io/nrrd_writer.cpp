// Attached NRRD writer. Written atomically: a temporary file beside the target, renamed over it
// only when complete, so a failure never leaves a half file (the old one stays).
//
// Geometry round-trips exactly: numbers use 17 significant digits, and since a reader must
// split "space directions" into spacing x unit direction (which can differ from ours in the
// last bit), two key:=value pairs carry our exact spacing and direction. Other tools ignore
// them; our reader uses them only when they agree with the standard fields.
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <unistd.h>

#include "nrrd_header.h"

namespace voxray {
namespace {

const char* nrrd_type_name(VoxelType t) {
    switch (t) {
        case VoxelType::u8: return "uint8";
        case VoxelType::i8: return "int8";
        case VoxelType::u16: return "uint16";
        case VoxelType::i16: return "int16";
        case VoxelType::u32: return "uint32";
        case VoxelType::i32: return "int32";
        case VoxelType::f32: return "float";
    }
    return "?";
}

std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string vec(const Vec3d& v) { return "(" + num(v.x) + "," + num(v.y) + "," + num(v.z) + ")"; }

std::string header_text(const Volume& vol, bool gzip) {
    const GridGeometry& g = vol.geometry();
    std::string space = io::canonical_nrrd_space(vol.space).value_or("3D-right-handed");
    std::string s = "NRRD0004\n# written by voxray " VOXRAY_VERSION "\n";
    s += std::string("type: ") + nrrd_type_name(vol.type()) + "\n";
    s += "dimension: 3\n";
    s += "space: " + space + "\n";
    s += "sizes: " + std::to_string(g.dims.x) + " " + std::to_string(g.dims.y) + " " + std::to_string(g.dims.z) + "\n";
    s += "space directions:";
    for (int a = 0; a < 3; ++a) s += " " + vec(g.direction[a] * g.spacing[a]);
    s += "\nspace origin: " + vec(g.origin) + "\n";
    s += "kinds: domain domain domain\n";
    s += std::string("endian: ") + (io::host_is_big_endian() ? "big" : "little") + "\n";
    s += std::string("encoding: ") + (gzip ? "gzip" : "raw") + "\n";
    if (auto it = vol.metadata.find("content"); it != vol.metadata.end() && it->second.find('\n') == std::string::npos)
        s += "content: " + it->second + "\n";
    s += "voxray_spacing:=" + num(g.spacing.x) + " " + num(g.spacing.y) + " " + num(g.spacing.z) + "\n";
    s += "voxray_direction:=";
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) s += num(g.direction[c][r]) + (c == 2 && r == 2 ? "" : " ");
    s += "\n\n";
    return s;
}

bool write_all(int fd, const void* data, size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w <= 0) return false;
        p += w;
        n -= size_t(w);
    }
    return true;
}

bool write_gzip(int fd, std::span<const std::byte> data) {
    z_stream zs{};
    if (deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) return false;
    std::vector<unsigned char> out(size_t(1) << 18);
    size_t done = 0;
    int ret = Z_OK;
    do {
        size_t chunk = std::min<size_t>(data.size() - done, 1u << 30);
        zs.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(data.data() + done));
        zs.avail_in = uInt(chunk);
        done += chunk;
        int flush = done == data.size() ? Z_FINISH : Z_NO_FLUSH;
        do {
            zs.next_out = out.data();
            zs.avail_out = uInt(out.size());
            ret = deflate(&zs, flush);
            if (ret == Z_STREAM_ERROR || !write_all(fd, out.data(), out.size() - zs.avail_out)) {
                deflateEnd(&zs);
                return false;
            }
        } while (zs.avail_out == 0);
    } while (done < data.size());
    deflateEnd(&zs);
    return ret == Z_STREAM_END;
}

}  // namespace

void write_nrrd(const Volume& volume, const std::string& path, bool gzip) {
    if (volume.voxel_count() == 0 || volume.size_bytes() != volume.voxel_count() * voxel_size(volume.type()))
        throw Error(path + ": cannot write an empty volume");
    std::string tmp = path + ".tmp-XXXXXX";
    int fd = ::mkstemp(tmp.data());
    if (fd < 0) throw Error(path + ": cannot create a temporary file beside it: " + std::strerror(errno));
    std::string header = header_text(volume, gzip);
    bool ok = write_all(fd, header.data(), header.size());
    if (ok) ok = gzip ? write_gzip(fd, volume.bytes()) : write_all(fd, volume.bytes().data(), volume.size_bytes());
    ok = (::fsync(fd) == 0) && ok;
    ok = (::close(fd) == 0) && ok;
    // mkstemp makes the file 0600; give it the usual permissions for a data file.
    std::error_code ec;
    std::filesystem::permissions(tmp, std::filesystem::perms(0644), ec);
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(tmp.c_str());
        throw Error(path + ": writing failed: " + std::strerror(err));
    }
}

}  // namespace voxray
