// A scalar volume: its geometry, its voxels in their native type, and what was measured about
// it on load (value range). Data only; reconstruction lives in volume/sampler.h, classification
// in classify/ (STYLE habit 3: data, reader and classification apart).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "voxray/volume/grid_geometry.h"
#include "voxray/volume/voxel_buffer.h"
#include "voxray/volume/voxel_type.h"

namespace voxray {

class Volume {
public:
    Volume() = default;
    // Allocates dims.x*dims.y*dims.z voxels of `type`, zero-filled. Callers that read a file
    // have already checked the size against the file and the memory cap (volume/io).
    Volume(const GridGeometry& geometry, VoxelType type);

    const GridGeometry& geometry() const { return m_geometry; }
    GridGeometry& geometry() { return m_geometry; }
    VoxelType type() const { return m_type; }
    const Vec3i& dims() const { return m_geometry.dims; }
    uint64_t voxel_count() const { return m_geometry.voxel_count(); }
    size_t size_bytes() const { return m_bytes.size(); }

    std::span<std::byte> bytes() { return {m_bytes.data(), m_bytes.size()}; }
    std::span<const std::byte> bytes() const { return {m_bytes.data(), m_bytes.size()}; }
    template <class T> T* data() { return reinterpret_cast<T*>(m_bytes.data()); }
    template <class T> const T* data() const { return reinterpret_cast<const T*>(m_bytes.data()); }

    // Linear index of (i,j,k); x fastest.
    size_t index(int i, int j, int k) const {
        return (size_t(k) * size_t(m_geometry.dims.y) + size_t(j)) * size_t(m_geometry.dims.x) + size_t(i);
    }
    // One voxel as double, for tools and tests (not the render hot path).
    double value(int i, int j, int k) const;
    void set_value(int i, int j, int k, double v);  // rounds and clamps to the type's range

    // Min/max over all voxels, NaN voxels ignored (f32). Computed by update_range().
    double min_value() const { return m_min; }
    double max_value() const { return m_max; }
    uint64_t nan_count() const { return m_nan_count; }
    void update_range();

    std::string name;         // for messages; usually the file name
    std::string value_unit;   // e.g. "HU" when the file says so; may be empty
    // The world frame the file's geometry is in, as a NRRD space name ("left-posterior-superior",
    // "right-anterior-superior", "3D-right-handed", ...); empty when the file does not say.
    // Readers keep the file's own frame (NIfTI is RAS, NRRD/DICOM/ITK often LPS), never convert.
    std::string space;
    // Stored-to-physical value mapping the file declares (NIfTI scl_slope/scl_inter): physical
    // = value_slope * stored + value_intercept. Voxels stay as stored; (1, 0) when none.
    double value_slope = 1.0, value_intercept = 0.0;
    // Other facts from the header, for `voxray info` (e.g. "content", "AnatomicalOrientation").
    std::map<std::string, std::string> metadata;

private:
    GridGeometry m_geometry;
    VoxelType m_type = VoxelType::u8;
    VoxelBuffer m_bytes;
    double m_min = 0.0, m_max = 0.0;
    uint64_t m_nan_count = 0;
};

}  // namespace voxray
