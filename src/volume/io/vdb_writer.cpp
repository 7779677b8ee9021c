// OpenVDB writer (voxray/volume/io/write_vdb.h, docs/openvdb.md). With vdb_reader.cpp the only
// files that include OpenVDB's headers.
//
// Geometry: voxel (i,j,k) of the volume is index (i,j,k) of the grid, and the grid's linear
// transform is world = origin + direction * diag(spacing) * (i,j,k) -- voxel centres on both
// sides, so Blender/Houdini place the data where voxray does. The exact spacing, direction and
// dense box are also kept as grid metadata ("voxray_*"), which our reader uses when they agree
// with the transform; other tools ignore them.
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>

#include "vdb_header.h"
#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"
#include "voxray/volume/io/write_vdb.h"

namespace voxray {
namespace {

openvdb::FloatGrid::Ptr make_grid(const Volume& volume, const VdbWriteOptions& options) {
    const GridGeometry& g = volume.geometry();
    const bool level_set = options.grid_class == VdbGridClass::level_set;
    double bg = options.background;
    if (level_set && !(bg > 0)) bg = std::max(std::abs(volume.min_value()), std::abs(volume.max_value()));
    const float background = float(bg);
    openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(background);
    grid->setName(options.grid_name);
    grid->setGridClass(level_set ? openvdb::GRID_LEVEL_SET : openvdb::GRID_FOG_VOLUME);

    openvdb::Mat4d m = openvdb::Mat4d::identity();
    for (int a = 0; a < 3; ++a)
        for (int r = 0; r < 3; ++r) m[a][r] = g.direction[a][r] * g.spacing[a];
    for (int r = 0; r < 3; ++r) m[3][r] = g.origin[r];
    grid->setTransform(openvdb::math::Transform::createLinearTransform(m));

    // Voxels equal to the background stay unset (inactive); a level set's interior at
    // -background is set inactive too, as OpenVDB's narrow band has it.
    auto acc = grid->getAccessor();
    const Vec3i d = g.dims;
    visit_voxel_type(volume.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* in = volume.data<T>();
        for (int k = 0; k < d.z; ++k)
            for (int j = 0; j < d.y; ++j)
                for (int i = 0; i < d.x; ++i) {
                    const float v = float(in[volume.index(i, j, k)]);
                    const openvdb::Coord ijk(i, j, k);
                    if (v == background) continue;
                    if (level_set && v == -background)
                        acc.setValueOff(ijk, v);
                    else
                        acc.setValueOn(ijk, v);
                }
    });
    grid->pruneGrid(0.f);

    grid->insertMeta("voxray_index_min", openvdb::Vec3IMetadata(openvdb::Vec3i(0, 0, 0)));
    grid->insertMeta("voxray_index_max", openvdb::Vec3IMetadata(openvdb::Vec3i(d.x - 1, d.y - 1, d.z - 1)));
    grid->insertMeta("voxray_spacing", openvdb::Vec3DMetadata(openvdb::Vec3d(g.spacing.x, g.spacing.y, g.spacing.z)));
    openvdb::Mat4d dir = openvdb::Mat4d::identity();
    for (int a = 0; a < 3; ++a)
        for (int r = 0; r < 3; ++r) dir[a][r] = g.direction[a][r];
    grid->insertMeta("voxray_direction", openvdb::Mat4DMetadata(dir));
    if (!volume.value_unit.empty()) grid->insertMeta("voxray_value_unit", openvdb::StringMetadata(volume.value_unit));
    if (!volume.space.empty()) grid->insertMeta("voxray_space", openvdb::StringMetadata(volume.space));
    if (auto it = volume.metadata.find("content"); it != volume.metadata.end())
        grid->insertMeta("voxray_content", openvdb::StringMetadata(it->second));
    return grid;
}

}  // namespace

void write_vdb(const Volume& volume, const std::string& path, const VdbWriteOptions& options) {
    if (volume.voxel_count() == 0) throw Error(path + ": cannot write an empty volume");
    const Vec3i d = volume.dims();
    if (d.x > (1 << 30) || d.y > (1 << 30) || d.z > (1 << 30)) throw Error(path + ": the volume is too large for OpenVDB's index space");
    io::ensure_openvdb_initialized();
    write_atomically(path, [&](const std::string& temp) {
        try {
            openvdb::GridPtrVec grids{make_grid(volume, options)};
            openvdb::io::File file(temp);
            file.write(grids);
            file.close();
        } catch (const openvdb::Exception& e) {
            throw Error(std::string("OpenVDB: ") + e.what());
        }
    });
}

}  // namespace voxray
