// NIfTI-1 (.nii, .nii.gz, and .hdr/.img pairs). Only the header struct comes from Debian's
// libnifti2-dev (<nifti/nifti1.h>, types only): libniftiio prints to stderr, exits on some
// errors and reads the whole file itself, and we want our own size checks before allocating
// (fuzzed), so the little header logic is here. qform follows nifti_quatern_to_mat44 exactly.
//
// Choices: sform is used when sform_code > 0, else qform when qform_code > 0, else pixdim alone
// (origin 0, identity; Volume::space left empty, since that is not a world frame). NIfTI's world
// is RAS, recorded as Volume::space = right-anterior-superior -- never converted to LPS.
// Spatial units (xyzt_units) are converted to mm. scl_slope/scl_inter are recorded in
// Volume::value_slope/value_intercept and the voxels stay native (DESIGN: never widened).
#include <nifti/nifti1.h>
#include <zlib.h>

#include <cmath>
#include <cstddef>
#include <cstring>

#include "readers.h"

namespace voxray::io {
namespace {

template <class T> void swap_field(T& v) {
    auto* b = reinterpret_cast<unsigned char*>(&v);
    std::reverse(b, b + sizeof(T));
}

void swap_used_fields(nifti_1_header& h) {
    swap_field(h.sizeof_hdr);
    for (auto& d : h.dim) swap_field(d);
    for (auto& p : h.pixdim) swap_field(p);
    for (auto* s : {&h.datatype, &h.bitpix, &h.qform_code, &h.sform_code}) swap_field(*s);
    for (auto* f : {&h.vox_offset, &h.scl_slope, &h.scl_inter, &h.quatern_b, &h.quatern_c, &h.quatern_d,
                    &h.qoffset_x, &h.qoffset_y, &h.qoffset_z})
        swap_field(*f);
    for (int i = 0; i < 4; ++i) { swap_field(h.srow_x[i]); swap_field(h.srow_y[i]); swap_field(h.srow_z[i]); }
}

[[noreturn]] void fail_at(const std::string& path, size_t offset, const std::string& msg) {
    SourceLoc loc;
    loc.file = path;
    loc.byte_offset = (long long)offset;
    throw Error(loc, msg);
}

std::optional<VoxelType> nifti_type(int dt) {
    switch (dt) {
        case DT_UINT8: return VoxelType::u8;
        case DT_INT8: return VoxelType::i8;
        case DT_INT16: return VoxelType::i16;
        case DT_UINT16: return VoxelType::u16;
        case DT_INT32: return VoxelType::i32;
        case DT_UINT32: return VoxelType::u32;
        case DT_FLOAT32: return VoxelType::f32;
    }
    return std::nullopt;
}

const char* nifti_type_name(int dt) {
    switch (dt) {
        case DT_BINARY: return "binary (1-bit)";
        case DT_COMPLEX64: return "complex64";
        case DT_FLOAT64: return "float64";
        case DT_RGB24: return "RGB24";
        case DT_INT64: return "int64";
        case DT_UINT64: return "uint64";
        case DT_FLOAT128: return "float128";
        case DT_COMPLEX128: return "complex128";
        case DT_COMPLEX256: return "complex256";
        case DT_RGBA32: return "RGBA32";
    }
    return nullptr;
}

// The quaternion form (NIfTI-1 "method 2"), as nifti_quatern_to_mat44 computes it.
void qform_geometry(const nifti_1_header& h, GridGeometry& g) {
    double b = h.quatern_b, c = h.quatern_c, d = h.quatern_d;
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {  // a sign-ambiguous 180-degree rotation: renormalise (b,c,d), a = 0
        a = 1.0 / std::sqrt(b * b + c * c + d * d);
        b *= a; c *= a; d *= a;
        a = 0.0;
    } else {
        a = std::sqrt(a);
    }
    double qfac = h.pixdim[0] < 0 ? -1.0 : 1.0;
    Mat3d r;  // columns
    r[0] = Vec3d(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c));
    r[1] = Vec3d(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b));
    r[2] = qfac * Vec3d(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b);
    g.direction = r;
    g.origin = Vec3d(h.qoffset_x, h.qoffset_y, h.qoffset_z);
}

void sform_geometry(const std::string& path, const nifti_1_header& h, GridGeometry& g) {
    for (int col = 0; col < 3; ++col) {
        Vec3d v(h.srow_x[col], h.srow_y[col], h.srow_z[col]);
        double len = glm::length(v);
        if (!std::isfinite(len) || len <= 0.0)
            fail_at(path, offsetof(nifti_1_header, srow_x) + 4 * size_t(col),
                    "sform column " + std::to_string(col) + " must be a finite non-zero vector");
        g.spacing[col] = len;
        g.direction[col] = v / len;
    }
    g.origin = Vec3d(h.srow_x[3], h.srow_y[3], h.srow_z[3]);
}

}  // namespace

Volume read_nifti(const std::string& path, const VolumeReadOptions& options) {
    file_size_or_throw(path, SourceLoc{path});
    nifti_1_header h{};
    {
        // gzread reads plain files too, so one path serves .nii and .nii.gz.
        gzFile z = gzopen(path.c_str(), "rb");
        if (!z) fail_at(path, 0, "cannot open");
        int got = gzread(z, &h, sizeof h);
        gzclose(z);
        if (got < int(sizeof h)) fail_at(path, size_t(std::max(got, 0)), "file ends inside the 348-byte NIfTI-1 header");
    }
    bool swapped = false;
    if (h.sizeof_hdr != 348) {
        swap_used_fields(h);
        swapped = true;
        if (h.sizeof_hdr != 348) {
            swap_field(h.sizeof_hdr);
            if (h.sizeof_hdr == 540) fail_at(path, 0, "NIfTI-2 is not supported (sizeof_hdr 540)");
            fail_at(path, 0, "sizeof_hdr is " + std::to_string(h.sizeof_hdr) + ", expected 348 (not a NIfTI-1 file)");
        }
    }
    bool single = std::memcmp(h.magic, "n+1", 4) == 0;
    if (!single && std::memcmp(h.magic, "ni1", 4) != 0)
        fail_at(path, offsetof(nifti_1_header, magic), "magic is not \"n+1\" or \"ni1\" (ANALYZE 7.5 is not supported)");
    const size_t dim_at = offsetof(nifti_1_header, dim);
    if (h.dim[0] < 1 || h.dim[0] > 7)
        fail_at(path, dim_at, "dim[0] is " + std::to_string(h.dim[0]) + ", must be 1 ... 7");
    int64_t dims[3] = {1, 1, 1};
    for (int a = 1; a <= h.dim[0]; ++a) {
        if (h.dim[a] < 1)
            fail_at(path, dim_at + 2 * size_t(a), "dim[" + std::to_string(a) + "] is " + std::to_string(h.dim[a]) + ", must be positive");
        if (a <= 3) dims[a - 1] = h.dim[a];
        else if (h.dim[a] > 1)
            fail_at(path, dim_at + 2 * size_t(a), std::to_string(h.dim[0]) + "-D NIfTI (dim[" + std::to_string(a) +
                                                      "] = " + std::to_string(h.dim[a]) + ") is not supported; voxray reads 3-D volumes");
    }
    const size_t dt_at = offsetof(nifti_1_header, datatype);
    auto type = nifti_type(h.datatype);
    if (!type) {
        const char* name = nifti_type_name(h.datatype);
        fail_at(path, dt_at, name ? std::string("datatype ") + name + " is not supported (uint8, int8, int16, "
                                    "uint16, int32, uint32, float32)"
                                  : "unknown datatype " + std::to_string(h.datatype));
    }
    if (h.bitpix != int(8 * voxel_size(*type)))
        fail_at(path, offsetof(nifti_1_header, bitpix), "bitpix " + std::to_string(h.bitpix) + " does not match datatype " +
                                                            voxel_type_name(*type));
    uint64_t bytes = checked_volume_bytes(dims, *type, options.memory_cap_bytes, SourceLoc{path, 0, 0, (long long)dim_at});

    GridGeometry g;
    for (int a = 0; a < 3; ++a) {
        float p = h.pixdim[a + 1];
        if (!std::isfinite(p) || p < 0)
            fail_at(path, offsetof(nifti_1_header, pixdim) + 4 * size_t(a + 1),
                    "pixdim[" + std::to_string(a + 1) + "] must be a positive spacing");
        g.spacing[a] = p > 0 ? p : 1.0;  // 0 is common for unused axes: spacing unknown
    }
    std::string space;
    if (h.sform_code > 0) {
        sform_geometry(path, h, g);
        space = "right-anterior-superior";
    } else if (h.qform_code > 0) {
        qform_geometry(h, g);
        space = "right-anterior-superior";
    }
    double unit = 1.0;  // to mm
    switch (XYZT_TO_SPACE(h.xyzt_units)) {
        case NIFTI_UNITS_METER: unit = 1000.0; break;
        case NIFTI_UNITS_MICRON: unit = 0.001; break;
    }
    g.spacing *= unit;
    g.origin *= unit;
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(g.origin[a]) || !std::isfinite(g.spacing[a]) || !(g.spacing[a] > 0))
            fail_at(path, offsetof(nifti_1_header, qoffset_x), "geometry is not finite");

    PayloadSpec spec;
    PayloadPart part;
    part.named_at = SourceLoc{path};
    if (single) {
        part.path = path;
        if (!(h.vox_offset >= 352.0f) || !(h.vox_offset < 1e15f))
            fail_at(path, offsetof(nifti_1_header, vox_offset), "vox_offset " + std::to_string(h.vox_offset) +
                                                                     " must be at least 352 in a .nii file");
        part.byte_skip = uint64_t(h.vox_offset);
    } else {
        std::string img = path;
        size_t dot = img.rfind(".hdr");
        if (dot == std::string::npos) fail_at(path, offsetof(nifti_1_header, magic), "\"ni1\" header must be a .hdr beside its .img");
        img.replace(dot, 4, ".img");
        part.path = img;
        part.byte_skip = h.vox_offset > 0 && h.vox_offset < 1e15f ? uint64_t(h.vox_offset) : 0;
    }
    spec.parts.push_back(part);
    spec.compression = Compression::automatic;
    spec.element_size = voxel_size(*type);
    spec.swap_bytes = spec.element_size > 1 && swapped;

    check_payload_fits(spec, bytes);
    Volume vol = allocate_volume(dims, *type, options, SourceLoc{path, 0, 0, (long long)dim_at});
    g.dims = vol.dims();
    vol.geometry() = g;
    vol.space = space;
    if (std::isfinite(h.scl_slope) && h.scl_slope != 0.0f && std::isfinite(h.scl_inter)) {
        vol.value_slope = h.scl_slope;
        vol.value_intercept = h.scl_inter;
    }
    if (h.descrip[0]) vol.metadata["descrip"] = std::string(h.descrip, strnlen(h.descrip, sizeof h.descrip));
    vol.metadata["transform"] = h.sform_code > 0 ? "sform" : h.qform_code > 0 ? "qform" : "pixdim";
    read_payload(spec, vol.bytes());
    return vol;
}

}  // namespace voxray::io
