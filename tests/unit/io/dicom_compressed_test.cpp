// Compressed DICOM transfer syntaxes, produced by GDCM's own gdcmconv (libgdcm-tools) from a
// series this test writes: the lossless ones must give every voxel exactly.
#include <gdcmReader.h>

#include <cstdlib>

#include "dicom_test_util.h"

namespace voxray {
namespace {

using test::TempDir;

bool have_gdcmconv() { return std::system("command -v gdcmconv >/dev/null 2>&1") == 0; }

std::string transfer_syntax_of(const std::string& file) {
    gdcm::Reader r;
    r.SetFileName(file.c_str());
    if (!r.ReadUpToTag(gdcm::Tag(0x0008, 0x0016))) return "?";
    return r.GetFile().GetHeader().GetDataSetTransferSyntax().GetString();
}

struct Syntax {
    const char* flag;
    const char* uid_prefix;  // the transfer syntax gdcmconv must have written
};

class DicomCompressed : public testing::TestWithParam<Syntax> {};

TEST_P(DicomCompressed, LosslessSyntaxGivesExactVoxels) {
    if (!have_gdcmconv()) GTEST_SKIP() << "gdcmconv (Debian libgdcm-tools) is not on PATH";
    TempDir tmp;
    // Unsigned 12-bit-like CT values with the usual intercept; a ramp JPEG cannot predict exactly.
    const Volume v = test::dicom_phantom({16, 12, 4}, {0.8, 0.8, 1.0}, {1, 2, 3}, test::oblique_rotation(),
                                         VoxelType::i16, -1024);
    const Volume truth = test::nrrd_truth(v, tmp);
    std::filesystem::create_directories(tmp.path() / "raw");
    std::filesystem::create_directories(tmp.path() / "packed");
    test::DicomSliceSpec s;
    s.is_signed = false, s.intercept = -1024;
    test::write_dicom_series(v, tmp.file("raw"), [](int k) { return "s" + std::to_string(k) + ".dcm"; }, s);
    for (int k = 0; k < 4; ++k) {
        const std::string in = tmp.file("raw/s" + std::to_string(k) + ".dcm");
        const std::string out = tmp.file("packed/s" + std::to_string(k) + ".dcm");
        const std::string cmd = std::string("gdcmconv ") + GetParam().flag + " '" + in + "' '" + out + "'";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        ASSERT_EQ(transfer_syntax_of(out).rfind(GetParam().uid_prefix, 0), 0u) << transfer_syntax_of(out);
    }
    VolumeReadOptions o;
    o.quiet = true;
    const Volume got = read_volume(tmp.file("packed"), o);
    EXPECT_EQ(got.type(), VoxelType::i16);
    test::expect_same_world_voxels(got, truth);
}

INSTANTIATE_TEST_SUITE_P(Syntaxes, DicomCompressed,
                         testing::Values(Syntax{"--jpeg", "1.2.840.10008.1.2.4.70"},
                                         Syntax{"--jpegls", "1.2.840.10008.1.2.4.80"},
                                         Syntax{"--j2k", "1.2.840.10008.1.2.4.90"},
                                         Syntax{"--rle", "1.2.840.10008.1.2.5"}),
                         [](const testing::TestParamInfo<Syntax>& i) {
                             std::string n = i.param.flag + 2;
                             return n;
                         });

}  // namespace
}  // namespace voxray
