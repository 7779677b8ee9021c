// OpenVDB reader (docs/openvdb.md). One of the two files that include OpenVDB's headers (with
// vdb_writer.cpp): they are heavy to compile.
//
// - Which grid: VolumeReadOptions::grid by name; else "density"; else the first float-valued
//   grid. Float, half (a float grid saved as half) and double grids read; others are refused.
// - Extent: the dense Volume covers the grid's active voxel bounding box (tiles included), or
//   the box a voxray writer recorded ("voxray_index_min/max") when it contains the active one --
//   so background-valued borders survive a round trip. The size is checked against the memory
//   cap before the dense volume is allocated (and, from the "file_bbox" statistics metadata,
//   before the tree is read).
// - Sparse values: fog volumes (and other classes) give inactive voxels the background value;
//   a level set keeps its inactive voxels' stored value, +background outside and -background
//   inside (OpenVDB's narrow band convention), so the interior reads negative.
// - Geometry: the transform must be linear (affine); voxel centre (i,j,k) -> world is the map.
//   Volume origin = world of the box's first voxel, spacing = lengths of the map's index-axis
//   columns, direction = those columns normalised. A frustum (non-linear) map is an error.
#include <openvdb/io/DelayedLoadMetadata.h>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <tbb/parallel_for.h>

#include "readers.h"
#include "vdb_header.h"

namespace voxray::io {

void ensure_openvdb_initialized() {
    static std::once_flag once;
    std::call_once(once, [] {
        openvdb::initialize();
        // The delayed-load metadata every OpenVDB 10 file carries ("file_delayed_load") is read
        // with counts and blosc sizes from the file, unchecked (io/DelayedLoadMetadata.cc).
        // voxray never loads lazily: unregistered, the type is read as its stated bytes and dropped.
        openvdb::io::DelayedLoadMetadata::unregisterType();
    });
}

namespace {

bool float_valued(const openvdb::GridBase& g) {
    return g.isType<openvdb::FloatGrid>() || g.isType<openvdb::DoubleGrid>();
}

std::string grid_list(const openvdb::GridPtrVec& grids) {
    std::string s;
    for (const auto& g : grids) {
        if (!s.empty()) s += ", ";
        s += "'" + g->getName() + "' (" + g->valueType() + (g->saveFloatAsHalf() ? " as half" : "") + ", " +
             openvdb::GridBase::gridClassToString(g->getGridClass()) + ")";
    }
    return s.empty() ? "none" : s;
}

// The grid the caller asked for, or the default choice; `why` says how it was chosen.
openvdb::GridBase::Ptr choose_grid(const std::string& path, const openvdb::GridPtrVec& grids, const std::string& wanted,
                                   std::string& why) {
    if (!wanted.empty()) {
        for (const auto& g : grids)
            if (g->getName() == wanted) {
                if (!float_valued(*g))
                    throw Error(path + ": grid '" + wanted + "' holds " + g->valueType() +
                                " values; voxray reads float, half or double grids (grids: " + grid_list(grids) + ")");
                why = "asked for";
                return g;
            }
        throw Error(path + ": no grid named '" + wanted + "'; the file has " + grid_list(grids));
    }
    for (const auto& g : grids)
        if (g->getName() == "density" && float_valued(*g)) {
            why = "the grid named density";
            return g;
        }
    for (const auto& g : grids)
        if (float_valued(*g)) {
            why = "the first float-valued grid";
            return g;
        }
    throw Error(path + ": no float, half or double grid to read; the file has " + grid_list(grids));
}

struct IndexBox {
    int64_t lo[3], hi[3];
    int64_t dim(int a) const { return hi[a] - lo[a] + 1; }
};

// The "voxray_index_min/max" box our writer records, if present and sane.
std::optional<IndexBox> recorded_box(const openvdb::GridBase& g) {
    auto lo = g.getMetadata<openvdb::Vec3IMetadata>("voxray_index_min");
    auto hi = g.getMetadata<openvdb::Vec3IMetadata>("voxray_index_max");
    if (!lo || !hi) return std::nullopt;
    IndexBox b;
    for (int a = 0; a < 3; ++a) {
        b.lo[a] = lo->value()[a];
        b.hi[a] = hi->value()[a];
        if (b.hi[a] < b.lo[a]) return std::nullopt;
    }
    return b;
}

// The statistics box OpenVDB writes with each grid ("file_bbox_min/max"), read with the metadata
// alone: the memory cap can refuse an absurd grid before its tree is read.
std::optional<IndexBox> statistics_box(const openvdb::GridBase& g) {
    auto lo = g.getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN);
    auto hi = g.getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MAX);
    if (!lo || !hi) return std::nullopt;
    IndexBox b;
    for (int a = 0; a < 3; ++a) {
        b.lo[a] = lo->value()[a];
        b.hi[a] = hi->value()[a];
        if (b.hi[a] < b.lo[a]) return std::nullopt;  // an empty grid's statistics
    }
    return b;
}

void check_box(const std::string& path, const IndexBox& b, const VolumeReadOptions& options, const char* what) {
    const int64_t dims[3] = {b.dim(0), b.dim(1), b.dim(2)};
    try {
        checked_volume_bytes(dims, VoxelType::f32, options.memory_cap_bytes, SourceLoc{path});
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + " (" + what + ")");
    }
}

// Index -> world of the grid's linear map as our GridGeometry, with `box.lo` as voxel (0,0,0).
GridGeometry geometry_of(const std::string& path, const openvdb::GridBase& g, const IndexBox& box) {
    const openvdb::math::MapBase::ConstPtr map = g.transform().baseMap();
    if (!map->isLinear())
        throw Error(path + ": grid '" + g.getName() + "' has a " + map->type() +
                    " transform; voxray reads linear (affine) transforms only");
    // Row-vector convention: world = (i, j, k, 1) * M, so row a is index axis a's world step.
    const openvdb::Mat4d m = map->getAffineMap()->getMat4();
    GridGeometry geo;
    Mat3d linear;
    for (int a = 0; a < 3; ++a) {
        const Vec3d col(m[a][0], m[a][1], m[a][2]);
        const double len = glm::length(col);
        if (!(len > 0) || !std::isfinite(len))
            throw Error(path + ": grid '" + g.getName() + "': the transform's index axis " + std::to_string(a) +
                        " has no length (singular map)");
        geo.spacing[a] = len;
        geo.direction[a] = col / len;
        linear[a] = col;
    }
    // Our writer records the exact spacing and direction (splitting a column into length x unit
    // vector may differ in the last bit); use them when they reproduce the map.
    auto sp = g.getMetadata<openvdb::Vec3DMetadata>("voxray_spacing");
    auto di = g.getMetadata<openvdb::Mat4DMetadata>("voxray_direction");
    if (sp && di) {
        GridGeometry exact = geo;
        for (int a = 0; a < 3; ++a) {
            exact.spacing[a] = sp->value()[a];
            for (int r = 0; r < 3; ++r) exact.direction[a][r] = di->value()[a][r];
        }
        const Mat3d l = exact.world_from_index_linear();
        double err = 0, scale = 0;
        for (int a = 0; a < 3; ++a) {
            err = std::max(err, glm::length(l[a] - linear[a]));
            scale = std::max(scale, glm::length(linear[a]));
        }
        if (err <= 1e-12 * scale) geo = exact;
    }
    const openvdb::Vec3d o = map->applyMap(openvdb::Vec3d(double(box.lo[0]), double(box.lo[1]), double(box.lo[2])));
    geo.origin = Vec3d(o[0], o[1], o[2]);
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(geo.origin[a])) throw Error(path + ": grid '" + g.getName() + "': the transform is not finite");
    return geo;
}

template <class GridT>
void fill_dense(const GridT& grid, const IndexBox& box, bool keep_inactive, Volume& vol) {
    using V = typename GridT::ValueType;
    const V background = grid.background();
    float* out = vol.data<float>();
    const Vec3i d = vol.dims();
    tbb::parallel_for(0, d.z, [&](int k) {
        auto acc = grid.getConstAccessor();
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const openvdb::Coord ijk(int(box.lo[0] + i), int(box.lo[1] + j), int(box.lo[2] + k));
                V v;
                const bool on = acc.probeValue(ijk, v);
                out[vol.index(i, j, k)] = float(on || keep_inactive ? v : background);
            }
    });
}

std::string class_name(openvdb::GridClass c) {
    switch (c) {
        case openvdb::GRID_LEVEL_SET: return "level set";
        case openvdb::GRID_FOG_VOLUME: return "fog volume";
        case openvdb::GRID_STAGGERED: return "staggered";
        default: return "unknown";
    }
}

Volume read_grid(const std::string& path, const VdbHeader& header, openvdb::io::File& file,
                 const VolumeReadOptions& options) {
    const openvdb::GridPtrVecPtr metas = file.readAllGridMetadata();
    std::string why;
    const openvdb::GridBase::Ptr meta = choose_grid(path, *metas, options.grid, why);
    const std::string name = meta->getName();
    if (auto b = statistics_box(*meta)) check_box(path, *b, options, "the grid's recorded bounding box");
    check_vdb_tree(path, header, name, options.memory_cap_bytes);

    const openvdb::GridBase::Ptr grid = file.readGrid(name);
    const openvdb::CoordBBox active = grid->evalActiveVoxelBoundingBox();
    IndexBox box{};
    const bool empty = active.empty();
    for (int a = 0; a < 3; ++a) {
        box.lo[a] = empty ? 0 : active.min()[a];
        box.hi[a] = empty ? 0 : active.max()[a];
    }
    std::string extent = empty ? "no active voxels: one background voxel" : "the active voxel bounding box";
    if (auto rec = recorded_box(*grid)) {
        bool contains = true;
        for (int a = 0; a < 3 && !empty; ++a) contains = contains && rec->lo[a] <= box.lo[a] && box.hi[a] <= rec->hi[a];
        if (contains) {
            box = *rec;
            extent = "the box voxray recorded";
        }
    }
    check_box(path, box, options, extent.c_str());
    const GridGeometry geo0 = geometry_of(path, *grid, box);
    GridGeometry geo = geo0;
    geo.dims = Vec3i(int(box.dim(0)), int(box.dim(1)), int(box.dim(2)));
    Volume vol(geo, VoxelType::f32);

    const bool level_set = grid->getGridClass() == openvdb::GRID_LEVEL_SET;
    if (auto f = openvdb::GridBase::grid<openvdb::FloatGrid>(grid))
        fill_dense(*f, box, level_set, vol);
    else if (auto dbl = openvdb::GridBase::grid<openvdb::DoubleGrid>(grid))
        fill_dense(*dbl, box, level_set, vol);

    vol.name = name;
    vol.metadata["vdb_grid"] = name + (metas->size() > 1 ? " (" + why + ", of " + grid_list(*metas) + ")" : "");
    vol.metadata["vdb_grid_class"] = class_name(grid->getGridClass());
    vol.metadata["vdb_value_type"] = grid->valueType() + (grid->saveFloatAsHalf() ? " (stored as half)" : "");
    vol.metadata["vdb_extent"] = extent + ", index " + std::to_string(box.lo[0]) + "," + std::to_string(box.lo[1]) +
                                 "," + std::to_string(box.lo[2]) + " .. " + std::to_string(box.hi[0]) + "," +
                                 std::to_string(box.hi[1]) + "," + std::to_string(box.hi[2]);
    if (level_set) {
        // The automatic scene and `voxray info` can tell a signed distance (iso 0 is the surface).
        vol.metadata["signed_distance"] = "world units (mm), negative inside; surface at 0";
        vol.value_unit = "mm";
    }
    if (auto u = grid->getMetadata<openvdb::StringMetadata>("voxray_value_unit")) vol.value_unit = u->value();
    if (auto s = grid->getMetadata<openvdb::StringMetadata>("voxray_space")) vol.space = s->value();
    return vol;
}

}  // namespace

Volume read_vdb(const std::string& path, const VolumeReadOptions& options) {
    ensure_openvdb_initialized();
    const VdbHeader header =
        check_vdb_structure(path, [](const std::string& type) { return openvdb::Metadata::isRegisteredType(type); });
    try {
        openvdb::io::File file(path);
        file.open(/*delayLoad=*/false);  // everything read now, while the errors can be caught
        Volume vol = read_grid(path, header, file, options);
        file.close();
        return vol;
    } catch (const Error&) {
        throw;
    } catch (const openvdb::Exception& e) {
        throw Error(path + ": OpenVDB: " + e.what());
    } catch (const std::bad_alloc&) {
        throw Error(path + ": OpenVDB ran out of memory reading the file (corrupt sizes?)");
    } catch (const std::exception& e) {
        throw Error(path + ": OpenVDB: " + e.what());
    }
}

}  // namespace voxray::io
