// Raw reader (layout from the caller) and TIFF stacks through OpenImageIO.
#include <OpenImageIO/imageio.h>

#include "io_test_util.h"

namespace voxray {
namespace {

using test::TempDir;

VolumeReadOptions raw_options(VoxelType t, bool big = false, uint64_t header = 0) {
    VolumeReadOptions o;
    RawLayout l;
    l.dims = Vec3i(3, 4, 5);
    l.type = t;
    l.spacing = Vec3d(0.5, 1, 2);
    l.big_endian = big;
    l.header_bytes = header;
    o.raw = l;
    return o;
}

TEST(RawReader, BothEndiannessesHeaderAndGzip) {
    TempDir dir;
    auto vals = test::ramp<int32_t>(3, 4, 5);
    test::write_file(dir.file("le.raw"), test::to_bytes(vals));
    test::write_file(dir.file("be.raw"), "0123456789" + test::to_bytes_swapped(vals));
    test::write_file(dir.file("z.raw.gz"), test::gzip_bytes(test::to_bytes(vals)));
    test::write_file(dir.file("z.bin"), test::gzip_bytes(test::to_bytes(vals)));  // gzip by magic only
    EXPECT_EQ(read_volume(dir.file("le.raw"), raw_options(VoxelType::i32)).value(2, 3, 4), 432);
    EXPECT_EQ(read_volume(dir.file("be.raw"), raw_options(VoxelType::i32, true, 10)).value(2, 3, 4), 432);
    EXPECT_EQ(read_volume(dir.file("z.raw.gz"), raw_options(VoxelType::i32)).value(1, 1, 1), 111);
    Volume v = read_volume(dir.file("z.bin"), raw_options(VoxelType::i32));
    EXPECT_EQ(v.value(1, 1, 1), 111);
    test::expect_vec_near(v.geometry().world_from_index({1, 1, 1}), {0.5, 1, 2});
}

TEST(RawReader, SizeMismatchIsAnError) {
    TempDir dir;
    test::write_file(dir.file("s.raw"), std::string(59, '\0'));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "raw file has 59 bytes but header 0 + 3 x 4 x 5 u8 voxels is 60",
                        test::error_of([&] { read_volume(dir.file("s.raw"), raw_options(VoxelType::u8)); }));
    test::write_file(dir.file("l.raw.gz"), test::gzip_bytes(std::string(61, '\0')));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "decompressed data too long",
                        test::error_of([&] { read_volume(dir.file("l.raw.gz"), raw_options(VoxelType::u8)); }));
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "raw volume needs its layout",
                        test::error_of([&] { read_volume(dir.file("s.raw")); }));
}

void write_tiff_pages(const std::string& path, int pages, OIIO::TypeDesc type, int first_value) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    std::vector<OIIO::ImageSpec> specs(size_t(pages), OIIO::ImageSpec(3, 4, 1, type));
    ASSERT_TRUE(out->open(path, pages, specs.data()));
    for (int p = 0; p < pages; ++p) {
        if (p > 0) ASSERT_TRUE(out->open(path, specs[size_t(p)], OIIO::ImageOutput::AppendSubimage));
        std::vector<uint16_t> px;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 3; ++i) px.push_back(uint16_t(first_value + i + 10 * j + 100 * p));
        // Hand the pixels over in the file's own type: OIIO would rescale a u16 -> u8 conversion.
        std::vector<uint8_t> px8(px.begin(), px.end());
        if (type == OIIO::TypeDesc::UINT8)
            ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px8.data()));
        else
            ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
    }
    out->close();
}

TEST(TiffStack, MultiPagePatternAndFolder) {
    TempDir dir;
    write_tiff_pages(dir.file("stack.tif"), 5, OIIO::TypeDesc::UINT16, 0);
    Volume v = read_volume(dir.file("stack.tif"));
    EXPECT_EQ(v.type(), VoxelType::u16);
    EXPECT_EQ(v.dims(), Vec3i(3, 4, 5));
    EXPECT_EQ(v.value(2, 3, 4), 432);
    std::filesystem::create_directory(dir.file("series"));
    for (int k = 0; k < 3; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "series/s%03d.tif", k + 1);
        write_tiff_pages(dir.file(name), 1, OIIO::TypeDesc::UINT8, 100 * k);
    }
    VolumeReadOptions o;
    o.raw = RawLayout{};
    o.raw->spacing = Vec3d(0.1, 0.2, 0.3);
    for (const std::string& p : {dir.file("series/s%03d.tif"), dir.file("series")}) {
        Volume s = read_volume(p, o);
        EXPECT_EQ(s.type(), VoxelType::u8) << p;
        EXPECT_EQ(s.dims(), Vec3i(3, 4, 3)) << p;
        EXPECT_EQ(s.value(1, 2, 2), 221) << p;
        test::expect_vec_near(s.geometry().spacing, {0.1, 0.2, 0.3});
    }
}

TEST(TiffStack, RejectsMultiChannel) {
    TempDir dir;
    auto out = OIIO::ImageOutput::create(dir.file("rgb.tif"));
    OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(dir.file("rgb.tif"), spec));
    std::vector<uint8_t> px(12, 1);
    out->write_image(OIIO::TypeDesc::UINT8, px.data());
    out->close();
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "has 3 channels", test::error_of([&] { read_volume(dir.file("rgb.tif")); }));
}

}  // namespace
}  // namespace voxray
