// --initial-transform / --save-transform files: the plain 4x4 text and ITK/Slicer transforms,
// checked against matrices worked out by hand, round trips, and malformed files that must cite
// file:line:col.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "voxray/analysis/compare/transform_file.h"
#include "voxray/core/error.h"

namespace voxray {
namespace {

void expect_matrix_near(const Mat4d& a, const Mat4d& b, double tol = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "row " << r << " column " << c;
}

std::string error_of(const std::string& text) {
    try {
        parse_transform_text(text, "t.txt");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// p -> (-y + 1, x + 2, z + 3): a quarter turn about z, then a shift.
Mat4d quarter_turn_and_shift() {
    Mat4d m(0.0);
    m[0] = glm::dvec4(0, 1, 0, 0);   // x -> +y
    m[1] = glm::dvec4(-1, 0, 0, 0);  // y -> -x
    m[2] = glm::dvec4(0, 0, 1, 0);
    m[3] = glm::dvec4(1, 2, 3, 1);
    return m;
}

TEST(TransformFile, PlainRowsWithCommentsAndCommas) {
    const Mat4d m = parse_transform_text("# a quarter turn\n0 -1 0 1\n1, 0, 0, 2\n0 0 1 3 # z\n\n0 0 0 1\n", "t.txt");
    expect_matrix_near(m, quarter_turn_and_shift());
    expect_matrix_near(parse_transform_text("0 -1 0 1\n1 0 0 2\n0 0 1 3\n", "t.txt"), quarter_turn_and_shift());
}

TEST(TransformFile, PlainRoundTripIsExact) {
    Mat4d m = quarter_turn_and_shift();
    m[3] = glm::dvec4(0.1, -1.0 / 3.0, 1e-7, 1);
    m[0] *= 1.0 + 1e-9;
    expect_matrix_near(parse_transform_text(transform_file_text(m, false, "a comment"), "t.txt"), m, 0.0);
}

TEST(TransformFile, ItkEulerIsTheInverseOfTheMeshMotion) {
    // ITK maps fixed -> moving: p -> Rz(90) p + (1, 2, 3). The mesh's motion is its inverse.
    const std::string tfm = "#Insight Transform File V1.0\n#Transform 0\nTransform: Euler3DTransform_double_3_3\n"
                            "Parameters: 0 0 1.5707963267948966 1 2 3\nFixedParameters: 0 0 0 0\n";
    const Mat4d m = parse_transform_text(tfm, "t.tfm");
    expect_matrix_near(m, glm::inverse(quarter_turn_and_shift()), 1e-12);
    // The same rotation as a versor (0, 0, sin 45 deg), and as an affine.
    const std::string versor = "#Insight Transform File V1.0\nTransform: VersorRigid3DTransform_double_3_3\n"
                               "Parameters: 0 0 0.70710678118654752 1 2 3\nFixedParameters: 0 0 0\n";
    expect_matrix_near(parse_transform_text(versor, "t.tfm"), m, 1e-12);
    const std::string affine = "#Insight Transform File V1.0\nTransform: AffineTransform_double_3_3\n"
                               "Parameters: 0 -1 0 1 0 0 0 0 1 1 2 3\nFixedParameters: 0 0 0\n";
    expect_matrix_near(parse_transform_text(affine, "t.tfm"), m, 1e-12);
}

TEST(TransformFile, ItkCentreOfRotation) {
    // p -> A (p - c) + c + t with c = (10, 0, 0), A the quarter turn, t = 0: c stays put.
    const std::string affine = "#Insight Transform File V1.0\nTransform: AffineTransform_double_3_3\n"
                               "Parameters: 0 -1 0 1 0 0 0 0 1 0 0 0\nFixedParameters: 10 0 0\n";
    const Mat4d m = parse_transform_text(affine, "t.tfm");
    const Vec3d fixed_point = Vec3d(m * glm::dvec4(10, 0, 0, 1));
    EXPECT_NEAR(glm::length(fixed_point - Vec3d(10, 0, 0)), 0.0, 1e-12);
}

TEST(TransformFile, ItkRoundTrip) {
    const Mat4d m = quarter_turn_and_shift();
    expect_matrix_near(parse_transform_text(transform_file_text(m, true), "t.tfm"), m, 1e-12);
}

TEST(TransformFile, WritesAtomicallyByExtension) {
    const auto dir = std::filesystem::temp_directory_path() / "voxray-transform-test";
    std::filesystem::create_directories(dir);
    const Mat4d m = quarter_turn_and_shift();
    write_transform_file((dir / "a.tfm").string(), m);
    write_transform_file((dir / "a.txt").string(), m);
    expect_matrix_near(read_transform_file((dir / "a.tfm").string()), m, 1e-12);
    expect_matrix_near(read_transform_file((dir / "a.txt").string()), m, 0.0);
    std::filesystem::remove_all(dir);
}

TEST(TransformFile, MalformedFilesCiteWhere) {
    EXPECT_NE(error_of("1 0 0 0\n0 1 0 0\n0 0 x 0\n").find("t.txt:3:5: expected a finite number, got 'x'"), std::string::npos)
        << error_of("1 0 0 0\n0 1 0 0\n0 0 x 0\n");
    EXPECT_NE(error_of("1 0 0\n").find("t.txt:1:1: a row of the matrix has 4 numbers, this one has 3"), std::string::npos);
    EXPECT_NE(error_of("1 0 0 0\n0 1 0 0\n").find("found 2 rows"), std::string::npos);
    EXPECT_NE(error_of("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n").find("t.txt:4:1: the last row must be 0 0 0 1"), std::string::npos);
    EXPECT_NE(error_of("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 0 0 0\n").find("more than 4 rows"), std::string::npos);
    EXPECT_NE(error_of("1 0 0 nan\n0 1 0 0\n0 0 1 0\n").find("finite number"), std::string::npos);
    EXPECT_NE(error_of("").find("found 0 rows"), std::string::npos);
    const std::string itk = "#Insight Transform File V1.0\nTransform: EulerTransform_double_3_3\nParameters: 0 0 0 0 0 0\n";
    EXPECT_NE(error_of(itk).find("did you mean 'Euler3DTransform'"), std::string::npos) << error_of(itk);
    const std::string few = "#Insight Transform File V1.0\nTransform: Euler3DTransform_double_3_3\nParameters: 0 0 0\n";
    EXPECT_NE(error_of(few).find("t.txt:3:1: Euler3DTransform_double_3_3 has 6 parameters, the file gives 3"), std::string::npos)
        << error_of(few);
    const std::string two_d = "#Insight Transform File V1.0\nTransform: AffineTransform_double_2_2\nParameters: 1 0 0 1 0 0\n";
    EXPECT_NE(error_of(two_d).find("a 3-D transform"), std::string::npos);
    const std::string singular = "#Insight Transform File V1.0\nTransform: AffineTransform_double_3_3\n"
                                 "Parameters: 0 0 0 0 0 0 0 0 0 1 2 3\n";
    EXPECT_NE(error_of(singular).find("singular"), std::string::npos);
    EXPECT_NE(error_of("#Insight Transform File V1.0\n").find("without a 'Transform:' line"), std::string::npos);
    EXPECT_THROW(read_transform_file("/nonexistent/t.txt"), Error);
}

// The malformed-transform corpus (tests/data/malformed-transforms): each file must fail with its
// EXPECTED.tsv message, naming itself; every file is listed.
TEST(TransformFile, MalformedCorpusFailsWithTheListedMessages) {
    const std::string dir = std::string(VOXRAY_TEST_DATA_DIR) + "/malformed-transforms";
    std::ifstream table(dir + "/EXPECTED.tsv");
    ASSERT_TRUE(table);
    std::string line;
    int checked = 0;
    while (std::getline(table, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const std::string name = line.substr(0, tab), expected = line.substr(tab + 1);
        std::string message = "(no error)";
        try {
            read_transform_file(dir + "/" + name);
        } catch (const Error& e) {
            message = e.what();
        }
        EXPECT_NE(message.find(expected), std::string::npos) << name << "\n  got: " << message << "\n  want: " << expected;
        EXPECT_NE(message.find(name), std::string::npos) << "the message must name the file: " << message;
        ++checked;
    }
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().filename() != "EXPECTED.tsv";
    EXPECT_EQ(files, checked) << "every file in " << dir << " is listed in EXPECTED.tsv";
    EXPECT_GE(checked, 15);
}

}  // namespace
}  // namespace voxray
