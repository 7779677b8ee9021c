// The G-code reader's words and modes against hand-computed positions: rapid/linear, modal
// motion, absolute and incremental, inches, work offsets, G53, feed/spindle/tool, comments and
// number forms, program end, the skip option and the file reader.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gcode_test_util.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

GcodeProgram parse(const std::string& text, const GcodeOptions& options = {}) {
    return parse_gcode(text, "t.nc", options);
}

std::string error_of(const std::string& text) { return test::gcode_error(text, "t.nc"); }

void expect_near(const Vec3d& got, const Vec3d& want, double tol = 1e-12) { test::expect_near(got, want, tol); }

}  // namespace

TEST(GcodeWords, RapidAndLinearWithModalMotion) {
    const GcodeProgram p = parse("G0 X1 Y2 Z3\nG1 X4\nY5\nZ-1\nG0 Z10\n");
    ASSERT_EQ(p.moves.size(), 5u);
    EXPECT_EQ(p.moves[0].kind, MoveKind::rapid);
    expect_near(p.moves[0].from, Vec3d(0, 0, 0));
    expect_near(p.moves[0].to, Vec3d(1, 2, 3));
    EXPECT_EQ(p.moves[1].kind, MoveKind::linear);
    expect_near(p.moves[1].to, Vec3d(4, 2, 3));
    // Lines of coordinates only repeat G1.
    EXPECT_EQ(p.moves[2].kind, MoveKind::linear);
    expect_near(p.moves[2].to, Vec3d(4, 5, 3));
    EXPECT_EQ(p.moves[3].kind, MoveKind::linear);
    expect_near(p.moves[3].from, Vec3d(4, 5, 3));
    expect_near(p.moves[3].to, Vec3d(4, 5, -1));
    EXPECT_EQ(p.moves[4].kind, MoveKind::rapid);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(p.moves[i].line, i + 1);
    EXPECT_EQ(p.rapid_count, 2u);
    EXPECT_EQ(p.linear_count, 3u);
    // |(1,2,3)| + 11 for the rapids; 3 + 3 + 4 for the cuts.
    EXPECT_NEAR(p.rapid_length, std::sqrt(14.0) + 11.0, 1e-12);
    EXPECT_NEAR(p.cut_length, 10.0, 1e-12);
    expect_near(p.bounds_lo, Vec3d(0, 0, -1));
    expect_near(p.bounds_hi, Vec3d(4, 5, 10));
}

TEST(GcodeWords, TwoDigitCodesSpacesCaseAndNumberForms) {
    const GcodeProgram p = parse("g00 x.5 y-1. z+2\nG 01 X 10 Y-.25\nn10 g1x1y2z3\nG1X-0.5\n");
    ASSERT_EQ(p.moves.size(), 4u);
    EXPECT_EQ(p.moves[0].kind, MoveKind::rapid);
    expect_near(p.moves[0].to, Vec3d(0.5, -1, 2));
    EXPECT_EQ(p.moves[1].kind, MoveKind::linear);
    expect_near(p.moves[1].to, Vec3d(10, -0.25, 2));
    expect_near(p.moves[2].to, Vec3d(1, 2, 3));
    expect_near(p.moves[3].to, Vec3d(-0.5, 2, 3));
}

TEST(GcodeWords, CommentsBlankLinesTapeMarksAndLineNumbers) {
    const GcodeProgram p = parse(
        "\xEF\xBB\xBF%\n"  // a UTF-8 byte-order mark first
        "O1000 (PART-7; a semicolon inside parentheses)\n"
        "\n"
        "   \t\n"
        "(only a comment)\n"
        "N5 G0 (mid-line comment) X1 ; trailing comment with ( and G1 X99\n"
        "N10 G1 Y1 (two) (comments)\r\n"
        "; a whole-line semicolon comment\n"
        "%\n");
    ASSERT_EQ(p.moves.size(), 2u);
    expect_near(p.moves[0].to, Vec3d(1, 0, 0));
    EXPECT_EQ(p.moves[0].line, 6);
    expect_near(p.moves[1].to, Vec3d(1, 1, 0));
    EXPECT_EQ(p.moves[1].line, 7);
    EXPECT_EQ(p.lines, 9);
}

TEST(GcodeWords, IncrementalAndAbsolute) {
    const GcodeProgram p = parse("G0 X1 Y1\nG91 G1 X2 Y-3\nX1\nZ-0.5\nG90 X0 Y0\n");
    ASSERT_EQ(p.moves.size(), 5u);
    expect_near(p.moves[1].to, Vec3d(3, -2, 0));
    expect_near(p.moves[2].to, Vec3d(4, -2, 0));
    expect_near(p.moves[3].to, Vec3d(4, -2, -0.5));
    expect_near(p.moves[4].to, Vec3d(0, 0, -0.5));
}

TEST(GcodeWords, InchesAreConvertedCoordinatesAndFeed) {
    // G20 on the line applies to the line's own words; the feed is inches per minute.
    const GcodeProgram p = parse("G20 G1 X1 Y0.5 F10\nG21 X10\nG20 G91 Z-0.1\n");
    ASSERT_EQ(p.moves.size(), 3u);
    expect_near(p.moves[0].to, Vec3d(25.4, 12.7, 0));
    EXPECT_NEAR(p.moves[0].feed, 254.0, 1e-12);
    expect_near(p.moves[1].to, Vec3d(10, 12.7, 0));
    // The feed keeps its speed in mm/min when the units change without a new F.
    EXPECT_NEAR(p.moves[1].feed, 254.0, 1e-12);
    expect_near(p.moves[2].to, Vec3d(10, 12.7, -2.54), 1e-12);
}

TEST(GcodeWords, WorkOffsetsAndMachineCoordinates) {
    GcodeOptions o;
    o.work_offsets[54] = Vec3d(100, 200, 50);
    o.work_offsets[55] = Vec3d(-10, 0, 0);
    o.start = Vec3d(0, 0, 80);
    const GcodeProgram p = parse(
        "G0 X1 Y2\n"            // G54 is the default; Z stays at the start's 80
        "G55 X1\n"              // the same program X on another origin: 1 - 10
        "G53 G0 Z0\n"           // machine coordinates, this line only
        "Z1\n"                  // back in G55 (offset z 0)
        "G91 X5\n"              // incremental moves ignore the offset
        "G90 G56 X0 Y0 Z0\n",   // not in the map: a zero offset
        o);
    ASSERT_EQ(p.moves.size(), 6u);
    expect_near(p.moves[0].from, Vec3d(0, 0, 80));
    expect_near(p.moves[0].to, Vec3d(101, 202, 80));
    expect_near(p.moves[1].to, Vec3d(-9, 202, 80));
    expect_near(p.moves[2].to, Vec3d(-9, 202, 0));
    expect_near(p.moves[3].to, Vec3d(-9, 202, 1));
    expect_near(p.moves[4].to, Vec3d(-4, 202, 1));
    expect_near(p.moves[5].to, Vec3d(0, 0, 0));
    EXPECT_NE(error_of("G54 G59 X1\n").find("t.nc:1:5: G59 and G54 on one line: they are of one modal group"),
              std::string::npos);
    EXPECT_NE(error_of("G91 G53 G0 Z0\n").find("t.nc:1:5: G53 (machine coordinates) needs G90"), std::string::npos);
}

TEST(GcodeWords, FeedSpindleToolsAndLengthOffset) {
    const GcodeProgram p = parse(
        "G1 X1 F300\n"               // before any M3 and M6: spindle 0, tool 0
        "T3 M6\n"
        "S12000 M3\n"
        "G43 H3 Z5\n"
        "X2 F150.5\n"
        "T7\n"                       // prepared, not yet active
        "X3\n"
        "M6 G49 M5 M9\n"
        "X4\n"
        "M4 M8 X5\n"
        "T2 M6 G43 X6\n");           // G43 without H takes the tool's number
    ASSERT_EQ(p.moves.size(), 7u);
    const Move* m = p.moves.data();
    EXPECT_EQ(m[0].feed, 300.0);
    EXPECT_EQ(m[0].spindle, 0.0);
    EXPECT_EQ(m[0].tool, 0);
    EXPECT_EQ(m[1].tool, 3);           // G43 H3 Z5
    EXPECT_EQ(m[1].spindle, 12000.0);
    EXPECT_EQ(m[1].length_offset, 3);
    EXPECT_EQ(m[2].feed, 150.5);
    EXPECT_EQ(m[3].tool, 3);           // T7 only prepared
    EXPECT_EQ(m[4].tool, 7);           // after M6
    EXPECT_EQ(m[4].spindle, 0.0);      // M5
    EXPECT_EQ(m[4].length_offset, 0);  // G49
    EXPECT_EQ(m[5].spindle, 12000.0);  // M4 with the last S
    EXPECT_EQ(m[6].tool, 2);
    EXPECT_EQ(m[6].length_offset, 2);
    EXPECT_EQ(p.tool_changes, (std::vector<int>{3, 7, 2}));
}

TEST(GcodeWords, ProgramEndIgnoresLaterLines) {
    for (const char* end : {"M30", "M2", "M02"}) {
        const GcodeProgram p = parse(std::string("G1 X1\n") + end + "\nG1 X2\nthis is not G-code #1\n");
        ASSERT_EQ(p.moves.size(), 1u) << end;
        EXPECT_EQ(p.end_line, 2);
        EXPECT_EQ(p.lines, 2);
    }
    EXPECT_EQ(parse("G1 X1\n").end_line, 0);
}

TEST(GcodeWords, HarmlessModesAreAccepted) {
    const GcodeProgram p =
        parse("G17 G21 G40 G49 G80 G90 G94\nG91.1\nG61\nG61.1\nG64 P0.01\nG69 G97 G98\nG99\nM0\nM1\nM7\nG4 P0.5\nG0 X1\n");
    ASSERT_EQ(p.moves.size(), 1u);
    EXPECT_TRUE(p.warnings.empty());
}

TEST(GcodeWords, ZeroLengthMovesAndModeOnlyLinesAddNoMove) {
    const GcodeProgram p = parse("G0 X0 Y0 Z0\nG1\nG1 F100\nX0\nG1 X1\n");
    ASSERT_EQ(p.moves.size(), 1u);
    EXPECT_EQ(p.moves[0].line, 5);
    const GcodeProgram none = parse("");
    EXPECT_TRUE(none.moves.empty());
    EXPECT_GT(none.bounds_lo.x, none.bounds_hi.x);  // empty box
}

TEST(GcodeWords, CoordinatesNeedAMotionMode) {
    EXPECT_NE(error_of("X1\n").find("t.nc:1:1: X: no motion mode (G0, G1, G2, G3) is in effect"), std::string::npos);
    EXPECT_NE(error_of("G1 X1\nG80\nY1\n").find("t.nc:3:1: Y: no motion mode"), std::string::npos);
    EXPECT_NE(error_of("G80 X1\n").find("(G80 cancels it)"), std::string::npos);
}

TEST(GcodeWords, SkipTurnsErrorsIntoWarningsAndKeepsModes) {
    GcodeOptions o;
    o.skip_unsupported = true;
    // Line 2 would switch to G91 and inches; skipped whole, it changes nothing.
    const GcodeProgram p = parse("G1 X1\nG91 G20 G28 Z0\nG41 D1 X5\nX2 Q3\nX3\n", o);
    ASSERT_EQ(p.moves.size(), 2u);
    expect_near(p.moves[1].to, Vec3d(3, 0, 0));
    EXPECT_EQ(p.moves[1].line, 5);
    ASSERT_EQ(p.warnings.size(), 3u);
    EXPECT_NE(p.warnings[0].find("t.nc:2:9: G28 is not supported (return to a reference position"), std::string::npos)
        << p.warnings[0];
    EXPECT_NE(p.warnings[0].find("; line skipped"), std::string::npos);
    EXPECT_NE(p.warnings[1].find("t.nc:3:1: G41 is not supported (cutter radius compensation"), std::string::npos);
    EXPECT_NE(p.warnings[2].find("t.nc:4:4: letter Q is not in the accepted subset"), std::string::npos);
    // Without the option the first one throws.
    EXPECT_NE(error_of("G1 X1\nG91 G20 G28 Z0\n").find("t.nc:2:9: G28"), std::string::npos);
}

TEST(GcodeWords, SkippedWarningsAreCapped) {
    GcodeOptions o;
    o.skip_unsupported = true;
    std::string text;
    for (size_t i = 0; i < kGcodeMaxWarnings + 5; ++i) text += "G28\n";
    const GcodeProgram p = parse(text, o);
    EXPECT_EQ(p.warnings.size(), kGcodeMaxWarnings);
    EXPECT_EQ(p.warnings_dropped, 5u);
}

TEST(GcodeWords, CapsOnLineLengthAndProgramSize) {
    EXPECT_NE(error_of("G1 X1\n(" + std::string(5000, 'a') + ")\n").find("t.nc:2:4097: line of 5002 characters; at most 4096"),
              std::string::npos);
    const std::string big(kGcodeMaxTextBytes + 1, ' ');
    EXPECT_NE(error_of(big).find("programs are read up to 64 MiB"), std::string::npos);
}

TEST(GcodeWords, ReadsAFileAndNamesItInMessages) {
    const std::string path = (std::filesystem::temp_directory_path() / "voxray_gcode_words_test.nc").string();
    {
        std::ofstream f(path);
        f << "G0 X1\nG1 Y2\nG7 X1\n";
    }
    GcodeOptions o;
    o.skip_unsupported = true;
    const GcodeProgram p = read_gcode_file(path, o);
    EXPECT_EQ(p.file, path);
    EXPECT_EQ(p.moves.size(), 2u);
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_EQ(p.warnings[0].rfind(path + ":3:1: G7 is not supported", 0), 0u) << p.warnings[0];
    std::filesystem::remove(path);
    try {
        read_gcode_file(path);
        ADD_FAILURE() << "no error for a missing file";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), path + ": no such file");
    }
}
