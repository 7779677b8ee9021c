// The sweep's files: CSV rows, JSON points, an SVG with every point labelled; image metrics.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "voxray/analysis/sweep.h"

using namespace voxray;

namespace {

std::string slurp(const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::vector<SweepPoint> points() {
    SweepPoint a, b;
    a.overrides = {"volume.step=0.5"};
    a.seconds = 1.0;
    a.error = {0.1, 0.5, 2.0};
    a.pareto = true;
    b.overrides = {"volume.step=2", "render.refinement=none"};
    b.seconds = 2.0;
    b.error = {0.2, 0.7, 3.0};
    return {a, b};
}

}  // namespace

TEST(SweepOutput, WritesCsvJsonAndSvg) {
    const auto dir = std::filesystem::temp_directory_path() / "voxray_sweep_output_test";
    std::filesystem::create_directories(dir);
    write_sweep_csv(points(), (dir / "r.csv").string());
    write_sweep_json(points(), "rendered", (dir / "r.json").string());
    write_sweep_svg(points(), "test <chart>", (dir / "p.svg").string());
    const std::string csv = slurp((dir / "r.csv").string());
    EXPECT_EQ(csv, "settings,seconds,rmse,max_abs,mean_de2000,pareto\n"
                   "volume.step=0.5,1,0.1,0.5,2,1\n"
                   "volume.step=2 render.refinement=none,2,0.2,0.7,3,0\n");
    EXPECT_NE(slurp((dir / "r.json").string()).find("\"mean_de2000\": 3.0"), std::string::npos);
    const std::string svg = slurp((dir / "p.svg").string());
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find(">volume.step=0.5<"), std::string::npos);
    EXPECT_NE(svg.find(">volume.step=2 render.refinement=none<"), std::string::npos);
    EXPECT_NE(svg.find("test &lt;chart&gt;"), std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(SweepOutput, ImageErrorOfKnownDifference) {
    Film a(2, 1, AovSet{}), b(2, 1, AovSet{});
    a.rgba = {Vec4f(0.5f, 0.5f, 0.5f, 1.f), Vec4f(1.f, 1.f, 1.f, 1.f)};
    b.rgba = {Vec4f(0.5f, 0.5f, 0.5f, 1.f), Vec4f(1.f, 1.f, 0.7f, 1.f)};
    const ImageError e = compare_images(a, b);
    EXPECT_NEAR(e.max_abs, 0.3, 1e-6);
    EXPECT_NEAR(e.rmse, std::sqrt(0.09 / 6.0), 1e-6);
    const double de = delta_e_2000(lab_from_linear_srgb(Vec3d(1, 1, 1)), lab_from_linear_srgb(Vec3d(1, 1, 0.7)));
    EXPECT_NEAR(e.mean_de2000, 0.5 * de, 1e-6);  // 0.7f vs 0.7
    EXPECT_GT(de, 1.0);
}
