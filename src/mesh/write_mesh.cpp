// Binary STL and PLY writers. Both build the file in memory (a mesh is small beside the volume
// it came from) and hand it to the write-then-rename helper the image writers use.
#include "voxray/mesh/write_mesh.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <set>

#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"

namespace voxray {
namespace {

// Little-endian bytes whatever the host, as both formats require.
void put_u32(std::string& out, uint32_t v) {
    for (int b = 0; b < 4; ++b) out.push_back(char((v >> (8 * b)) & 0xffu));
}
void put_f32(std::string& out, float v) { put_u32(out, std::bit_cast<uint32_t>(v)); }
void put_vec(std::string& out, const Vec3f& v) {
    for (int a = 0; a < 3; ++a) put_f32(out, v[a]);
}

std::string lower_extension(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    const size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string stl_bytes(const TriangleMesh& mesh) {
    std::string out;
    out.reserve(84 + 50 * mesh.triangles.size());
    std::string header = "binary STL written by voxray";
    header.resize(80, ' ');
    out += header;
    put_u32(out, uint32_t(mesh.triangles.size()));
    for (const Triangle& t : mesh.triangles) {
        const Vec3f a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        const Vec3f n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        put_vec(out, len > 0.f ? n / len : Vec3f(0.f));  // a degenerate facet gets no normal
        put_vec(out, a);
        put_vec(out, b);
        put_vec(out, c);
        out.push_back(0);
        out.push_back(0);
    }
    return out;
}

std::string ply_bytes(const TriangleMesh& mesh, const std::vector<VertexScalar>& scalars) {
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by voxray\n";
    out += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    for (const VertexScalar& s : scalars) out += "property float " + s.name + "\n";
    out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
    out += "property list uchar uint vertex_indices\nend_header\n";
    out.reserve(out.size() + mesh.positions.size() * (12 + 4 * scalars.size()) + mesh.triangles.size() * 13);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        put_vec(out, mesh.positions[v]);
        for (const VertexScalar& s : scalars) put_f32(out, s.values[v]);
    }
    for (const Triangle& t : mesh.triangles) {
        out.push_back(3);
        for (int k = 0; k < 3; ++k) put_u32(out, t[k]);
    }
    return out;
}

void check_scalars(const TriangleMesh& mesh, const std::vector<VertexScalar>& scalars, const std::string& path) {
    std::set<std::string> seen{"x", "y", "z"};
    for (const VertexScalar& s : scalars) {
        const bool word = !s.name.empty() && std::all_of(s.name.begin(), s.name.end(), [](unsigned char c) {
            return std::isgraph(c);
        });
        if (!word) throw Error(path + ": vertex scalar name '" + s.name + "' is not one PLY word (no spaces, not empty)");
        if (!seen.insert(s.name).second)
            throw Error(path + ": vertex scalar '" + s.name + "' is given twice or clashes with x, y, z");
        if (s.values.size() != mesh.positions.size())
            throw Error(path + ": vertex scalar '" + s.name + "' has " + std::to_string(s.values.size()) +
                        " values for " + std::to_string(mesh.positions.size()) + " vertices");
    }
}

void write_file(const std::string& path, const std::string& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw Error(std::string("cannot open for writing: ") + std::strerror(errno));
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int err = errno;
    if (std::fclose(f) != 0 || !written) throw Error(std::string("cannot write: ") + std::strerror(written ? errno : err));
}

}  // namespace

void write_mesh(const TriangleMesh& mesh, const std::string& path, const std::vector<VertexScalar>& scalars) {
    const std::string ext = lower_extension(path);
    std::string bytes;
    if (ext == ".stl") {
        if (!scalars.empty())
            throw Error(path + ": STL cannot hold vertex scalars ('" + scalars[0].name + "'); write .ply instead");
        bytes = stl_bytes(mesh);
    } else if (ext == ".ply") {
        check_scalars(mesh, scalars, path);
        bytes = ply_bytes(mesh, scalars);
    } else {
        throw Error(path + ": unknown mesh extension '" + ext + "'; use .stl or .ply");
    }
    write_atomically(path, [&](const std::string& temp) { write_file(temp, bytes); });
}

}  // namespace voxray
