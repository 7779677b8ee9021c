// MetaImage reader: .mha LOCAL, .mhd + raw, .raw.gz, CompressedData (zlib), MSB byte order,
// HeaderSize, and index<->world from Offset + TransformMatrix (ITK's column order).
#include "io_test_util.h"

namespace voxray {
namespace {

using test::TempDir;

const char* kHead = "ObjectType = Image\nNDims = 3\nDimSize = 3 4 5\n";

TEST(MetaImageReader, AttachedLittleEndianShort) {
    TempDir dir;
    auto vals = test::ramp<int16_t>(3, 4, 5);
    test::write_file(dir.file("a.mha"), std::string(kHead) + "ElementType = MET_SHORT\nBinaryData = True\n"
                                        "BinaryDataByteOrderMSB = False\nAnatomicalOrientation = RAI\n"
                                        "ElementDataFile = LOCAL\n" + test::to_bytes(vals));
    Volume v = read_volume(dir.file("a.mha"));
    EXPECT_EQ(v.type(), VoxelType::i16);
    EXPECT_EQ(v.value(2, 3, 4), 432);
    EXPECT_EQ(v.space, "left-posterior-superior");
    EXPECT_EQ(v.metadata.at("AnatomicalOrientation"), "RAI");
}

TEST(MetaImageReader, DetachedBigEndianWithHeaderSize) {
    TempDir dir;
    auto vals = test::ramp<uint16_t>(3, 4, 5);
    test::write_file(dir.file("d.raw"), "HDR!" + test::to_bytes_swapped(vals));
    test::write_file(dir.file("d.mhd"), std::string(kHead) + "ElementType = MET_USHORT\nElementByteOrderMSB = True\n"
                                        "HeaderSize = 4\nElementDataFile = d.raw\n");
    EXPECT_EQ(read_volume(dir.file("d.mhd")).value(1, 2, 3), 321);
}

TEST(MetaImageReader, GzipDataFileAndZlibCompressedData) {
    TempDir dir;
    auto vals = test::ramp<float>(3, 4, 5);
    test::write_file(dir.file("g.raw.gz"), test::gzip_bytes(test::to_bytes(vals)));
    test::write_file(dir.file("g.mhd"), std::string(kHead) + "ElementType = MET_FLOAT\nElementDataFile = g.raw.gz\n");
    EXPECT_EQ(read_volume(dir.file("g.mhd")).value(2, 2, 2), 222);
    std::string z = test::deflate_bytes(test::to_bytes(vals), false);
    test::write_file(dir.file("z.mha"), std::string(kHead) + "ElementType = MET_FLOAT\nCompressedData = True\n"
                                        "CompressedDataSize = " + std::to_string(z.size()) +
                                        "\nElementDataFile = LOCAL\n" + z);
    EXPECT_EQ(read_volume(dir.file("z.mha")).value(0, 3, 1), 130);
}

TEST(MetaImageReader, OffsetAndTransformMatrixGiveIndexToWorld) {
    TempDir dir;
    // Columns: i along +y, j along -x, k along z (ITK lists axis i's direction first).
    test::write_file(dir.file("t.mha"), std::string(kHead) + "ElementType = MET_UCHAR\nElementSpacing = 0.5 2 3\n"
                                        "Offset = 1 2 3\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
                                        "ElementDataFile = LOCAL\n" + std::string(60, '\0'));
    const GridGeometry g = read_volume(dir.file("t.mha")).geometry();
    test::expect_vec_near(g.world_from_index({0, 0, 0}), {1, 2, 3});
    test::expect_vec_near(g.world_from_index({2, 0, 0}), {1, 3, 3});
    test::expect_vec_near(g.world_from_index({0, 1, 0}), {-1, 2, 3});
    test::expect_vec_near(g.world_from_index({0, 0, 4}), {1, 2, 15});
}

TEST(MetaImageReader, RejectsChannelsAndTypos) {
    TempDir dir;
    std::string p = dir.file("c.mha");
    test::write_file(p, std::string(kHead) + "ElementType = MET_UCHAR\nElementNumberOfChannels = 3\nElementDataFile = LOCAL\n");
    EXPECT_PRED_FORMAT2(testing::IsSubstring, p + ":5:27: ElementNumberOfChannels 3 is not supported",
                        test::error_of([&] { read_volume(p); }));
    test::write_file(p, std::string(kHead) + "ElementType = MET_UCHAR\nElementSpasing = 1 1 1\nElementDataFile = LOCAL\n");
    EXPECT_PRED_FORMAT2(testing::IsSubstring, p + ":5:1: unknown MetaImage key 'ElementSpasing'; did you mean 'ElementSpacing'?",
                        test::error_of([&] { read_volume(p); }));
    // A user field far from any key is kept, as MetaIO does.
    test::write_file(p, std::string(kHead) + "ElementType = MET_UCHAR\nMyScanner = X1\nElementDataFile = LOCAL\n" +
                            std::string(60, '\0'));
    EXPECT_EQ(read_volume(p).metadata.at("MyScanner"), "X1");
}

}  // namespace
}  // namespace voxray
