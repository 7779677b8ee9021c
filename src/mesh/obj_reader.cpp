// Wavefront OBJ through tinyobjloader: polygons are fan-triangulated by the loader, materials are
// not read (geometry only). tinyobjloader accepts out-of-range indices with a warning, so every
// index is checked here; its messages cite "line N", which becomes file:N.
#include <tiny_obj_loader.h>

#include <limits>
#include <regex>
#include <sstream>

#include "mesh_readers.h"

namespace voxray::mesh_io {
namespace {

// "Failed parse `f' line(e.g. zero value for face index. line 7.)" -> file:7: Failed parse ...
Error loader_error(const std::string& name, const std::string& message) {
    std::string first = message.substr(0, message.find('\n'));
    static const std::regex line_re(R"(line:? (\d+))");
    std::smatch m;
    if (std::regex_search(first, m, line_re)) {
        int line = 0;
        try {
            line = std::stoi(m[1].str());
        } catch (...) {
        }
        if (line > 0) return Error(at_line(name, line), "OBJ: " + first);
    }
    return Error(name + ": OBJ: " + first);
}

}  // namespace

void read_obj(std::string_view text, const std::string& name, const MeshReadOptions& options, MeshFile& file) {
    // tinyobjloader keeps doubles and per-corner index triples: about 3x the text at worst.
    check_memory(uint64_t(text.size()) * 3, options, at_byte(name, 0), "the OBJ loader's copies of the text");
    std::istringstream in{std::string(text)};
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    // No material reader: a "mtllib" line cannot open files beside the mesh.
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, /*triangulate=*/true);
    if (!ok) throw loader_error(name, err.empty() ? "tinyobjloader failed without a message" : err);
    const size_t nverts = attrib.vertices.size() / 3;
    if (nverts > std::numeric_limits<uint32_t>::max()) throw Error(name + ": OBJ has more than 2^32 vertices");
    TriangleMesh& mesh = file.mesh;
    size_t corners = 0;
    for (const auto& s : shapes) corners += s.mesh.indices.size();
    check_memory(nverts * sizeof(Vec3f) + corners / 3 * sizeof(Triangle), options, at_byte(name, 0), "the OBJ's vertices and triangles");
    mesh.positions.reserve(nverts);
    for (size_t i = 0; i < nverts; ++i)
        mesh.positions.emplace_back(float(attrib.vertices[3 * i]), float(attrib.vertices[3 * i + 1]),
                                    float(attrib.vertices[3 * i + 2]));
    size_t bad = 0, dropped_polys = 0;
    for (const auto& s : shapes) {
        size_t offset = 0;
        for (size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
            const size_t n = s.mesh.num_face_vertices[f];
            if (offset + n > s.mesh.indices.size()) break;
            if (n != 3) {
                ++dropped_polys;  // a polygon the loader could not triangulate (fewer than 3 corners)
                offset += n;
                continue;
            }
            Triangle t;
            bool in_range = true;
            for (size_t c = 0; c < 3; ++c) {
                const int v = s.mesh.indices[offset + c].vertex_index;
                in_range = in_range && v >= 0 && size_t(v) < nverts;
                t[int(c)] = uint32_t(v);
            }
            offset += n;
            if (!in_range) {
                ++bad;
                continue;
            }
            mesh.triangles.push_back(t);
        }
    }
    if (bad)
        throw Error(name + ": OBJ: " + std::to_string(bad) + " face(s) refer to a vertex that does not exist (" +
                    std::to_string(nverts) + " vertices)" +
                    (warn.empty() ? std::string() : "; " + warn.substr(0, warn.find('\n'))));
    if (dropped_polys) file.warnings.push_back(std::to_string(dropped_polys) + " faces with fewer than 3 corners: dropped");
    if (!warn.empty()) {
        std::istringstream ws(warn);
        for (std::string line; std::getline(ws, line);)
            if (!line.empty() && file.warnings.size() < 20) file.warnings.push_back("tinyobjloader: " + line);
    }
}

}  // namespace voxray::mesh_io
