// NRRD reader on files written by the test: attached and detached, raw and gzip, both byte
// orders, file lists, skips, and index<->world from space directions + origin.
#include "io_test_util.h"

namespace voxray {
namespace {

using test::TempDir;

std::string header(const std::string& type, const std::string& extra) {
    return "NRRD0004\n# a comment\ntype: " + type + "\ndimension: 3\nsizes: 3 4 5\n" + extra;
}

TEST(NrrdReader, AttachedRawLittleEndianInt16) {
    TempDir dir;
    auto vals = test::ramp<int16_t>(3, 4, 5);
    test::write_file(dir.file("a.nrrd"), header("short", "endian: little\nencoding: raw\nfoo:=bar\n\n") + test::to_bytes(vals));
    Volume v = read_volume(dir.file("a.nrrd"));
    EXPECT_EQ(v.type(), VoxelType::i16);
    EXPECT_EQ(v.dims(), Vec3i(3, 4, 5));
    EXPECT_EQ(v.value(2, 3, 4), 2 + 30 + 400);
    EXPECT_EQ(v.metadata.at("foo"), "bar");
    EXPECT_EQ(v.space, "");
}

TEST(NrrdReader, AttachedGzipBigEndianFloat) {
    TempDir dir;
    auto vals = test::ramp<float>(3, 4, 5);
    test::write_file(dir.file("a.nrrd"), header("float", "endian: big\nencoding: gzip\n\n") +
                                             test::gzip_bytes(test::to_bytes_swapped(vals)));
    Volume v = read_volume(dir.file("a.nrrd"));
    EXPECT_EQ(v.type(), VoxelType::f32);
    EXPECT_EQ(v.value(1, 2, 3), 1 + 20 + 300);
    EXPECT_EQ(v.max_value(), 2 + 30 + 400);
}

TEST(NrrdReader, DetachedGzipWithSkips) {
    TempDir dir;
    auto vals = test::ramp<uint16_t>(3, 4, 5);
    // line skip applies to the file, byte skip to the decompressed stream (NRRD spec).
    test::write_file(dir.file("d.raw.gz"), "junk line\n" + test::gzip_bytes("XXXX" + test::to_bytes(vals)));
    test::write_file(dir.file("d.nhdr"), header("uint16", "endian: little\nencoding: gz\nline skip: 1\nbyte skip: 4\n"
                                                          "data file: d.raw.gz\n"));
    Volume v = read_volume(dir.file("d.nhdr"));
    EXPECT_EQ(v.value(2, 1, 4), 2 + 10 + 400);
}

TEST(NrrdReader, ByteSkipMinusOneReadsTheEnd) {
    TempDir dir;
    auto vals = test::ramp<uint8_t>(3, 4, 5);
    test::write_file(dir.file("d.raw"), "some preamble of unknown length" + test::to_bytes(vals));
    test::write_file(dir.file("d.nhdr"), header("uchar", "encoding: raw\nbyte skip: -1\ndata file: d.raw\n"));
    EXPECT_EQ(read_volume(dir.file("d.nhdr")).value(1, 1, 1), 111);
}

TEST(NrrdReader, DataFileListAndPattern) {
    TempDir dir;
    auto vals = test::ramp<int32_t>(3, 4, 5);
    std::string bytes = test::to_bytes(vals);
    const size_t slice = bytes.size() / 5;
    std::string list = "data file: LIST\n";
    for (int k = 0; k < 5; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "s%02d.raw", k + 1);
        test::write_file(dir.file(name), bytes.substr(size_t(k) * slice, slice));
        list += std::string(name) + "\n";
    }
    test::write_file(dir.file("l.nhdr"), header("int32", "endian: little\nencoding: raw\n" + list));
    test::write_file(dir.file("p.nhdr"), header("int", "endian: little\nencoding: raw\ndata file: s%02d.raw 1 5 1\n"));
    for (const char* f : {"l.nhdr", "p.nhdr"}) {
        Volume v = read_volume(dir.file(f));
        EXPECT_EQ(v.value(2, 3, 4), 432) << f;
        EXPECT_EQ(v.value(0, 0, 2), 200) << f;
    }
}

TEST(NrrdReader, SpaceDirectionsAndOriginGiveIndexToWorld) {
    TempDir dir;
    auto vals = test::ramp<uint8_t>(3, 4, 5);
    // Axis i along -y with 0.5 mm, j along +x with 2 mm, k along z with 3 mm.
    test::write_file(dir.file("g.nrrd"), header("uint8", "encoding: raw\nspace: LPS\n"
                                                         "space directions: (0,-0.5,0) (2,0,0) (0,0,3)\n"
                                                         "space origin: (10,20,30)\nkinds: domain domain domain\n\n") +
                                             test::to_bytes(vals));
    Volume v = read_volume(dir.file("g.nrrd"));
    const GridGeometry& g = v.geometry();
    EXPECT_EQ(v.space, "left-posterior-superior");
    test::expect_vec_near(g.spacing, {0.5, 2, 3});
    test::expect_vec_near(g.world_from_index({0, 0, 0}), {10, 20, 30});
    test::expect_vec_near(g.world_from_index({2, 0, 0}), {10, 19, 30});
    test::expect_vec_near(g.world_from_index({0, 3, 0}), {16, 20, 30});
    test::expect_vec_near(g.world_from_index({1, 1, 1}), {12, 19.5, 33});
    test::expect_vec_near(g.index_from_world({12, 19.5, 33}), {1, 1, 1});
}

TEST(NrrdReader, SpacingsWithoutDirections) {
    TempDir dir;
    test::write_file(dir.file("s.nrrd"), header("uint8", "encoding: raw\nspacings: 0.25 nan 4\n\n") + std::string(60, '\1'));
    Volume v = read_volume(dir.file("s.nrrd"));
    test::expect_vec_near(v.geometry().spacing, {0.25, 1, 4});
}

TEST(NrrdReader, TwoDimensionalIsOneSlice) {
    TempDir dir;
    test::write_file(dir.file("2d.nrrd"), "NRRD0005\ntype: uint8\ndimension: 2\nsizes: 4 3\nencoding: raw\n\n" +
                                              std::string(12, '\7'));
    Volume v = read_volume(dir.file("2d.nrrd"));
    EXPECT_EQ(v.dims(), Vec3i(4, 3, 1));
    EXPECT_EQ(v.value(3, 2, 0), 7);
}

TEST(NrrdReader, ErrorsCiteLineAndColumn) {
    TempDir dir;
    std::string p = dir.file("e.nrrd");
    test::write_file(p, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 4 5\nencodnig: raw\n\n");
    EXPECT_PRED_FORMAT2(testing::IsSubstring, p + ":5:1: unknown NRRD field 'encodnig'; did you mean 'encoding'?",
                        test::error_of([&] { read_volume(p); }));
    test::write_file(p, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 4 5\nencoding: raw\nspacings: 1 1\n\n");
    EXPECT_PRED_FORMAT2(testing::IsSubstring, p + ":6:11: spacings has 2 entries but dimension is 3",
                        test::error_of([&] { read_volume(p); }));
    test::write_file(p, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 -4 5\nencoding: raw\n\n");
    EXPECT_PRED_FORMAT2(testing::IsSubstring, p + ":4:10: size -4 must be positive",
                        test::error_of([&] { read_volume(p); }));
}

TEST(NrrdReader, MemoryCapIsCheckedBeforeAllocating) {
    TempDir dir;
    test::write_file(dir.file("big.nrrd"), header("float", "endian: little\nencoding: raw\n\n") + std::string(240, '\0'));
    VolumeReadOptions opt;
    opt.memory_cap_bytes = 100;
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "more than the memory cap",
                        test::error_of([&] { read_volume(dir.file("big.nrrd"), opt); }));
}

}  // namespace
}  // namespace voxray
