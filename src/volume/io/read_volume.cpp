// Format detection and dispatch. Content decides first (magic bytes), then the extension, so a
// mis-named file still reads and a raw file cannot be mistaken for a header.
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "readers.h"
#include "voxray/volume/io/dicom.h"

namespace voxray {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
    size_t n = std::strlen(suffix);
    return s.size() >= n && io::lower(std::string_view(s).substr(s.size() - n)) == suffix;
}

std::string head_bytes(const std::string& path, size_t n) {
    std::string out(n, '\0');
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return {};
    out.resize(std::fread(out.data(), 1, n, f));
    std::fclose(f);
    return out;
}

bool is_nifti_header(const std::string& b) {
    if (b.size() < 348) return false;
    unsigned char s[4];
    std::memcpy(s, b.data(), 4);
    bool le = s[0] == 0x5c && s[1] == 0x01 && s[2] == 0 && s[3] == 0;
    bool be = s[3] == 0x5c && s[2] == 0x01 && s[1] == 0 && s[0] == 0;
    return (le || be) && (b.compare(344, 4, std::string("n+1\0", 4)) == 0 || b.compare(344, 4, std::string("ni1\0", 4)) == 0);
}

}  // namespace

VolumeFormat detect_volume_format(const std::string& path, const VolumeReadOptions& options) {
    std::error_code ec;
    // A folder is a DICOM series when it holds DICOM files, else a TIFF stack.
    if (std::filesystem::is_directory(path, ec)) return is_dicom_path(path) ? VolumeFormat::dicom : VolumeFormat::tiff;
    if (path.find('%') != std::string::npos) return VolumeFormat::tiff;
    std::string b = head_bytes(path, 348);
    if (b.size() >= 132 && b.compare(128, 4, "DICM") == 0) return VolumeFormat::dicom;
    if (is_dicom_path(path)) return VolumeFormat::dicom;  // DICOMDIR by name
    if (b.compare(0, 7, "NRRD000") == 0) return VolumeFormat::nrrd;
    if (b.compare(0, 4, "II*\0", 4) == 0 || b.compare(0, 4, "MM\0*", 4) == 0) return VolumeFormat::tiff;
    if (is_nifti_header(b)) return VolumeFormat::nifti;
    // OpenVDB: the int64 0x56444220 (" BDV" as little-endian bytes).
    if (b.compare(0, 8, std::string(" BDV\0\0\0\0", 8)) == 0) return VolumeFormat::vdb;
    for (const char* key : {"ObjectType", "NDims", "ObjectSubType"})
        if (b.compare(0, std::strlen(key), key) == 0) return VolumeFormat::metaimage;
    if (ends_with(path, ".nrrd") || ends_with(path, ".nhdr")) return VolumeFormat::nrrd;
    if (ends_with(path, ".mha") || ends_with(path, ".mhd")) return VolumeFormat::metaimage;
    if (ends_with(path, ".nii") || ends_with(path, ".nii.gz")) return VolumeFormat::nifti;
    if (ends_with(path, ".tif") || ends_with(path, ".tiff")) return VolumeFormat::tiff;
    if (ends_with(path, ".dcm")) return VolumeFormat::dicom;
    if (ends_with(path, ".vdb")) return VolumeFormat::vdb;
    if (options.raw || ends_with(path, ".raw") || ends_with(path, ".raw.gz")) return VolumeFormat::raw;
    throw Error(path + ": cannot tell the volume format (known: .nrrd .nhdr .mha .mhd .nii .nii.gz .tif "
                       ".tiff .vdb .dcm, a DICOM folder or DICOMDIR, or raw with an explicit layout)");
}

Volume read_volume(const std::string& path, const VolumeReadOptions& options) {
    std::error_code ec;
    if (path.find('%') == std::string::npos && !std::filesystem::exists(path, ec))
        throw Error(path + ": file does not exist");
    Volume vol;
    switch (detect_volume_format(path, options)) {
        case VolumeFormat::raw: vol = io::read_raw(path, options); break;
        case VolumeFormat::nrrd: vol = io::read_nrrd(path, options); break;
        case VolumeFormat::metaimage: vol = io::read_metaimage(path, options); break;
        case VolumeFormat::nifti: vol = io::read_nifti(path, options); break;
        case VolumeFormat::tiff: vol = io::read_tiff_stack(path, options); break;
        case VolumeFormat::dicom: vol = io::read_dicom(path, options); break;
        case VolumeFormat::vdb: vol = io::read_vdb(path, options); break;
    }
    if (vol.name.empty()) vol.name = std::filesystem::path(path).filename().string();
    vol.update_range();
    return vol;
}

}  // namespace voxray
