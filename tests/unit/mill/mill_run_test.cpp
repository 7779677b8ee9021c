// End to end: a 20 x 20 x 10 mm block whose nominal part is the block minus a 3 mm deep slot;
// programs that cut it exactly, leave residue, plunge into the part, rapid through material and
// drive the shank into the stock. Expected figures come from the geometry, not from the code.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>

#include "../io/io_test_util.h"
#include "voxray/mill/report/mill_report.h"
#include "voxray/mesh/write_mesh.h"
#include "voxray/mill/simulate/mill_run.h"

using namespace voxray;
using namespace voxray::mill;

namespace {

// The part: the block [0,20]^2 x [-10,0] minus the slot x in [4,16], y in [7,13], z in [-3,1]
// -- what a 6 mm flat end mill cuts along y = 10 from x = 7 to 13 at z = -3.
const char* kScene = R"(
[mill]
gcode = "prog.nc"
part = "slotted"
voxel = 0.1
tolerance = 0.05
[mill.stock]
box = { min = [0, 0, -10], max = [20, 20, 0] }
[[tool]]
number = 1
type = "flat"
diameter = 6
flute_length = 5
shank_diameter = 6
shank_length = 20
[[csg]]
name = "slotted"
[csg.tree]
op = "difference"
children = [
  { primitive = "box", min = [0, 0, -10], max = [20, 20, 0] },
  { primitive = "box", min = [4, 7, -3], max = [16, 13, 1] },
]
)";

struct Job {
    test::TempDir dir;
    MillJob job;
};

std::unique_ptr<Job> job_with(const std::string& program, const std::vector<std::string>& sets = {},
                              const std::string& scene = kScene) {
    auto j = std::make_unique<Job>();
    std::ofstream(j->dir.file("prog.nc")) << program;
    std::ofstream(j->dir.file("scene.toml")) << scene;
    j->job = load_mill_job(j->dir.file("scene.toml"), sets);
    return j;
}

MillRun quiet_run(const MillJob& job, const std::atomic<bool>* cancel = nullptr) {
    MillRunOptions o;
    o.quiet = true;
    o.cancel = cancel;
    return run_mill(job, o);
}

// The slot cut exactly: the straight part of the slot is flat-ended, its ends are round (the
// tool is round) while the part's slot is square: residue in its four corners, nothing else.
const char* kSlot = "G21 G90\nT1 M6\nG0 X7 Y10 Z2\nG1 Z-3 F200\nG1 X13\nG0 Z5\nM30\n";

}  // namespace

TEST(MillRun, AnExactSlotLeavesOnlyTheRoundToolsCornerResidue) {
    const auto j = job_with(kSlot);
    const MillRun run = quiet_run(j->job);
    EXPECT_EQ(run.simulation.moves_done, run.program.moves.size());
    EXPECT_TRUE(run.simulation.events.empty());
    EXPECT_EQ(run.verify.gouge_regions, 0u) << "max gouge depth " << run.verify.max_gouge_depth;
    EXPECT_LT(run.verify.max_gouge_depth, 0.05);
    // Removed: the slot's stadium, 6 x 6 + pi 3^2, 3 mm deep.
    const double removed = (36.0 + kPi * 9.0) * 3.0;
    EXPECT_NEAR(run.simulation.removed_mm3, removed, 0.01 * removed);
    // Residue: the square ends minus the half discs, (6 x 3 - pi 9 / 2) x 2 ends x 3 mm deep.
    const double residue = 2.0 * (18.0 - kPi * 4.5) * 3.0;
    EXPECT_NEAR(run.verify.residue_volume_mm3, residue, 0.03 * residue) << "residue " << run.verify.residue_volume_mm3;
    // Thickness along the normal: on size on the slot's floor and where the tool's round end
    // touched the end wall (x = 4 on the centre line); 3 mm up through a corner's column.
    const Stock& stock = *run.stock;
    EXPECT_NEAR(thickness_along_normal(stock, Vec3d(10, 10, -3), Vec3d(0, 0, 1), 20.0), 0.0, 0.01);
    EXPECT_NEAR(thickness_along_normal(stock, Vec3d(4, 10, -1.5), Vec3d(1, 0, 0), 20.0), 0.0, 0.01);
    EXPECT_NEAR(thickness_along_normal(stock, Vec3d(4.2, 7.2, -3), Vec3d(0, 0, 1), 20.0), 3.0, 0.01);
    // ... and in the corner, along the wall's normal: to the tool's arc, centre (7, 10), r 3.
    const double to_arc = 7.0 - std::sqrt(9.0 - 2.8 * 2.8) - 4.0;  // at y = 7.2, from the wall x = 4
    EXPECT_NEAR(thickness_along_normal(stock, Vec3d(4, 7.2, -1.5), Vec3d(1, 0, 0), 20.0), to_arc, 0.01);
    EXPECT_GE(run.verify.max_thickness, 3.0 - 0.01);
    EXPECT_EQ(run.verify.excess_regions, 4u);
    for (const MillRegion& r : run.verify.regions) EXPECT_EQ(r.zone, 3) << zone_name(r.zone);
    EXPECT_TRUE(mill_passes(run));
}

TEST(MillRun, APlungeIntoThePartIsAGougeOfTheRightDepthAtItsLine) {
    // Line 7 plunges 1.2 mm below the slot's floor at x = 10.
    const auto j = job_with("G21 G90\nT1 M6\nG0 X7 Y10 Z2\nG1 Z-3 F200\nG1 X13\nG0 Z2\nG0 X10\nG1 Z-4.2\nG0 Z5\nM30\n");
    const MillRun run = quiet_run(j->job);
    EXPECT_EQ(run.verify.gouge_regions, 1u);
    EXPECT_NEAR(run.verify.max_gouge_depth, 1.2, 0.1 * 0.1) << "voxel 0.1: within a tenth of a voxel";
    ASSERT_FALSE(run.verify.regions.empty());
    const MillRegion* gouge = nullptr;
    for (const MillRegion& r : run.verify.regions)
        if (!r.patch.excess) gouge = &r;
    ASSERT_NE(gouge, nullptr);
    EXPECT_EQ(gouge->zone, -3);
    // The plunge G1 Z-4.2 (line 8) made it; the retract G0 Z5 (line 9) passes through it.
    EXPECT_EQ(gouge->lines, (std::vector<int>{8, 9}));
    // The gouge's volume: a 6 mm disc 1.2 mm deep.
    EXPECT_NEAR(run.verify.gouge_volume_mm3, kPi * 9.0 * 1.2, 0.05 * kPi * 9.0 * 1.2);
    EXPECT_FALSE(mill_passes(run));
}

TEST(MillRun, ARapidThroughMaterialAndAShankInTheStockAreReportedAtTheirLines) {
    // Line 4 is a rapid at z = -1 across the block's edge; line 6 ramps 7 mm deep, past the
    // 5 mm flutes, so the shank enters material the flutes never cut; line 7, the rapid retract,
    // then drags the shank and flutes through that material too.
    const auto j = job_with("G21 G90\nT1 M6\nG0 X-5 Y10 Z-1\nG0 X3\nG0 Z5\nG1 X10 Y10 Z-7 F100\nG0 Z5\nM30\n");
    const MillRun run = quiet_run(j->job);
    bool rapid = false, shank = false;
    for (const MillEvent& e : run.simulation.events) {
        if (e.kind == MillEvent::Kind::rapid_cut && e.line == 4) {
            // The flat end entered the block up to x = 3 (+ its radius), 1 mm deep: a 3 x 6 mm
            // rectangle and a half disc of radius 3.
            EXPECT_NEAR(e.volume_mm3, 18.0 + 4.5 * kPi, 0.02 * (18.0 + 4.5 * kPi));
            rapid = true;
        }
        if (e.kind == MillEvent::Kind::collision && e.line == 6) shank = true;
        EXPECT_TRUE(e.line == 4 || e.line == 6 || e.line == 7) << to_string(e.kind) << " at line " << e.line;
    }
    EXPECT_TRUE(rapid);
    EXPECT_TRUE(shank);
    EXPECT_FALSE(mill_passes(run));
}

TEST(MillRun, AFullCircleG2CutsAWallOfItsRadius) {
    // A G2 full circle of the tool centre, radius 3.5 about (10, 10), 2 mm deep with the 6 mm
    // flat: a round pocket of radius 6.5 (a 3.5 mm spot in its middle is left standing: 3.5 - 3
    // = 0.5 mm). Chords at the default tolerance (voxel / 10 = 0.01 mm) cut inside the circle
    // by at most that sagitta.
    const auto j = job_with("G21 G90\nT1 M6\nG0 X6.5 Y10 Z2\nG1 Z-2 F200\nG2 X6.5 Y10 I3.5 J0\nG0 Z5\nM30\n");
    const MillRun run = quiet_run(j->job);
    const Stock& stock = *run.stock;
    for (const double angle : {0.0, 0.7, 1.9, 3.3, 4.4, 5.8}) {
        const Vec3d dir(std::cos(angle), std::sin(angle), 0.0);
        // Along the ray from the centre at z = -1: the wall is where phi crosses 0 beyond r = 4.
        double lo = 4.0, hi = 9.0;
        for (int it = 0; it < 40; ++it) {
            const double m = 0.5 * (lo + hi);
            (stock.sample(Vec3d(10, 10, -1) + m * dir) > 0 ? lo : hi) = m;
        }
        EXPECT_NEAR(lo, 6.5, 0.1 * 0.1 + 0.01) << "angle " << angle;
        // The island: radius 0.5.
        lo = 0.0, hi = 3.0;
        for (int it = 0; it < 40; ++it) {
            const double m = 0.5 * (lo + hi);
            (stock.sample(Vec3d(10, 10, -1) + m * dir) < 0 ? lo : hi) = m;
        }
        EXPECT_NEAR(lo, 0.5, 0.1 * 0.1 + 0.01) << "angle " << angle;
    }
}

TEST(MillRun, AStockFromASceneObjectCutsLikeTheSameBox) {
    // The stock as a [[csg]] box instead of [mill.stock] box: voxelized, the same cut.
    std::string scene = kScene;
    scene.replace(scene.find("box = { min = [0, 0, -10], max = [20, 20, 0] }"), 46, "object = \"blank\"");
    scene += "[[csg]]\nname = \"blank\"\n[csg.tree]\nprimitive = \"box\"\nmin = [0, 0, -10]\nmax = [20, 20, 0]\n";
    const auto box = job_with(kSlot), object = job_with(kSlot, {}, scene);
    ASSERT_EQ(object->job.stock.shape, StockShape::object);
    const MillRun a = quiet_run(box->job), b = quiet_run(object->job);
    EXPECT_NEAR(b.simulation.removed_mm3, a.simulation.removed_mm3, 0.005 * a.simulation.removed_mm3);
    EXPECT_NEAR(b.verify.residue_volume_mm3, a.verify.residue_volume_mm3, 0.03 * a.verify.residue_volume_mm3);
    EXPECT_NEAR(b.stock->material_volume(), a.stock->material_volume(), 0.002 * a.stock->material_volume());
    // The voxelized stock's edges and corners are rounded by about half a voxel: the part's
    // sharp edges there lie outside the raw stock -- reported as such, not as gouges (12 edges
    // of 20 mm, a strip of ~0.06 mm each: under 2 % of the part's surface).
    EXPECT_EQ(b.verify.gouge_regions, 0u);
    EXPECT_GT(b.verify.no_stock_area_mm2, 0.0);
    EXPECT_LT(b.verify.no_stock_area_mm2, 0.02 * b.verify.surface_area_mm2);
    EXPECT_EQ(a.verify.no_stock_area_mm2, 0.0);
}

TEST(MillRun, EachFaceKnowsTheToolOperationAndLineThatMadeIt) {
    // T1 plunges (line 4) and cuts the slot (line 5); T2, a 4 mm ball, then cuts a shallow groove along y at x = 17,
    // outside the part's slot (a gouge, on purpose) in operation 2 (line 9).
    const std::string scene = std::string(kScene) +
                              "[[tool]]\nnumber = 2\ntype = \"ball\"\ndiameter = 4\nflute_length = 6\nshank_length = 20\n";
    const auto j = job_with("G21 G90\nT1 M6\nG0 X7 Y10 Z2\nG1 Z-3 F200\nG1 X13\nG0 Z5\nT2 M6\nG0 X17 Y3 Z-0.5\nG1 Y17\nG0 Z5\nM30\n",
                            {}, scene);
    const MillRun run = quiet_run(j->job);
    EXPECT_EQ(run.cut_by.tools, (std::vector<int>{1, 2}));
    const auto& P = run.verify.part_surface.positions;
    size_t plunge = 0, slot = 0, groove = 0, top = 0;
    for (size_t i = 0; i < P.size(); ++i) {
        const Vec3d p(P[i]);
        const bool floor = std::abs(p.z + 3) < 0.01;
        if (floor && (p.x - 7) * (p.x - 7) + (p.y - 10) * (p.y - 10) < 2.5 * 2.5) {  // under the plunge (line 4)
            EXPECT_EQ(run.cut_by.vertex_tool[i], 1);
            EXPECT_EQ(run.cut_by.vertex_line[i], 4);
            ++plunge;
        } else if (floor && p.x > 10.5 && p.x < 12.5 && std::abs(p.y - 10) < 2) {  // swept by the slot's pass
            EXPECT_EQ(run.cut_by.vertex_tool[i], 1);
            EXPECT_EQ(run.cut_by.vertex_operation[i], 1);
            EXPECT_EQ(run.cut_by.vertex_line[i], 5);
            ++slot;
        } else if (std::abs(p.z) < 0.01 && std::abs(p.x - 17) < 0.5 && p.y > 5 && p.y < 15) {  // the groove, over the top face
            EXPECT_EQ(run.cut_by.vertex_tool[i], 2);
            EXPECT_EQ(run.cut_by.vertex_operation[i], 2);
            EXPECT_EQ(run.cut_by.vertex_line[i], 9);
            ++groove;
        } else if (std::abs(p.z) < 0.01 && p.x < 3 && p.y < 3) {  // the raw stock's top, never cut
            EXPECT_EQ(run.cut_by.vertex_tool[i], 0);
            ++top;
        }
    }
    EXPECT_GT(plunge, 10u);
    EXPECT_GT(slot, 10u);
    EXPECT_GT(groove, 10u);
    EXPECT_GT(top, 10u);
}

TEST(MillRun, AMeshPartGetsTheThicknessAtItsOwnVertices) {
    // The part is the whole block as a mesh whose top and bottom faces are 5 x 5 grids of
    // vertices (the sides meet them at T-junctions: closed, as the voxelizer needs); the program
    // faces the top 0.5 mm down (rows 4 mm apart with a 6 mm flat, past every edge). The top
    // face's inner vertices lie 0.5 mm above the cut (thickness -0.5: a gouge), the bottom's on
    // the untouched stock face (0). (At the corners the normal is the diagonal of the three
    // faces: no single thickness.)
    test::TempDir dir;
    TriangleMesh block;
    auto grid_face = [&](float z, bool up) {
        const uint32_t base = uint32_t(block.positions.size());
        for (int j = 0; j <= 4; ++j)
            for (int i = 0; i <= 4; ++i) block.positions.push_back(Vec3f(5.f * i, 5.f * j, z));
        for (uint32_t j = 0; j < 4; ++j)
            for (uint32_t i = 0; i < 4; ++i) {
                const uint32_t a = base + j * 5 + i, b = a + 1, c = a + 6, d = a + 5;
                if (up) block.triangles.insert(block.triangles.end(), {Triangle(a, b, c), Triangle(a, c, d)});
                else block.triangles.insert(block.triangles.end(), {Triangle(a, c, b), Triangle(a, d, c)});
            }
    };
    grid_face(-10.f, false);  // vertices 0..24
    grid_face(0.f, true);     // 25..49
    const uint32_t c0 = 0, c1 = 4, c2 = 24, c3 = 20, t0 = 25, t1 = 29, t2 = 49, t3 = 45;  // the corners
    block.triangles.insert(block.triangles.end(), {Triangle(c0, c1, t1), Triangle(c0, t1, t0), Triangle(c1, c2, t2), Triangle(c1, t2, t1),
                                                   Triangle(c2, c3, t3), Triangle(c2, t3, t2), Triangle(c3, c0, t0), Triangle(c3, t0, t3)});
    write_mesh(block, dir.file("block.stl"));
    std::string program = "G21 G90\nT1 M6\nG0 X-4 Y-2 Z2\nG1 Z-0.5 F300\n";
    for (int row = 0; row <= 6; ++row)
        program += "G1 Y" + std::to_string(-2 + 4 * row) + "\nG1 X" + std::string(row % 2 ? "-4" : "24") + "\n";
    program += "G0 Z5\nM30\n";
    std::string scene = kScene;
    scene = scene.substr(0, scene.find("[[csg]]")) + "[[mesh]]\nname = \"slotted\"\nfile = \"block.stl\"\n";
    std::ofstream(dir.file("prog.nc")) << program;
    std::ofstream(dir.file("scene.toml")) << scene;
    const MillRun run = quiet_run(load_mill_job(dir.file("scene.toml")));
    ASSERT_TRUE(run.part_mesh);
    ASSERT_EQ(run.part_mesh_thickness.size(), run.part_mesh->positions.size());
    int checked = 0;
    for (size_t i = 0; i < run.part_mesh->positions.size(); ++i) {
        const Vec3f p = run.part_mesh->positions[i];
        if (p.x < 1 || p.x > 19 || p.y < 1 || p.y > 19) continue;  // the inner 3 x 3 of each grid
        EXPECT_NEAR(run.part_mesh_thickness[i], p.z == 0.f ? -0.5f : 0.f, 0.01) << "vertex " << i << " z " << p.z;
        ++checked;
    }
    EXPECT_EQ(checked, 18);
    // Every point of the removed slab's design surface lies 0.5 mm from what is left; near the
    // block's edges the normal tilts and the depth along it may be taken (it agrees within the
    // voxel the rule allows).
    EXPECT_NEAR(run.verify.max_gouge_depth, 0.5, 0.1 + 0.01);
}

TEST(MillRun, InterruptedRunsVerifyWhatWasSimulated) {
    const auto j = job_with(kSlot);
    std::atomic<bool> cancel{true};
    const MillRun run = quiet_run(j->job, &cancel);
    EXPECT_TRUE(run.simulation.cancelled);
    EXPECT_EQ(run.simulation.moves_done, 0u);
    // Nothing was cut: the slot is all residue, 12 x 6 x 3 mm.
    EXPECT_NEAR(run.verify.residue_volume_mm3, 216.0, 0.02 * 216.0);
    EXPECT_FALSE(mill_passes(run));
}

TEST(MillRun, AnUnknownToolIsAnErrorAtItsLine) {
    const auto j = job_with("G21 G90\nT7 M6\nG0 X7 Y10 Z2\nM30\n");
    try {
        quiet_run(j->job);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("prog.nc:3: T7 is not in the tool table"), std::string::npos) << e.what();
    }
}

TEST(MillRun, WritesEveryFileAndAReportThatNamesTheFigures) {
    const auto j = job_with(kSlot);
    const MillRun run = quiet_run(j->job);
    MillReportOptions o;
    o.render_width = 64;
    o.render_height = 48;
    const std::string out = j->dir.file("out");
    write_mill_outputs(j->job, run, out, o);
    for (const char* f : {"stock.nrrd", "residue.nrrd", "thickness.nrrd", "labels.nrrd", "part-thickness.ply", "report.json", "report.html", "part.png", "residue.png"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    const Volume labels = read_volume(out + "/labels.nrrd");
    EXPECT_EQ(labels.type(), VoxelType::u8);
    EXPECT_EQ(labels.dims(), run.stock->geometry().dims);
    const nlohmann::json json = mill_json(j->job, run);
    EXPECT_EQ(json["verdict"], "pass");
    EXPECT_EQ(json["regions"].size(), 4u);
    std::ifstream html(out + "/report.html");
    const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
    EXPECT_NE(page.find("excess 3"), std::string::npos);
    EXPECT_NE(page.find("data:image/png;base64,"), std::string::npos);
}

TEST(MillRun, TheLargestResidueIsTheScallopsCuspToATenthOfAVoxel) {
    // A plate finished by a 6 mm ball in parallel passes 2 mm apart, tip on the floor: the
    // scallop between passes is R - sqrt(R^2 - s^2 / 4) = 0.17157 mm high. The cusp lies between
    // the part surface's vertices, and the stock's voxel field rounds its kink off; the report's
    // maximum must still be the cusp's height within 0.1 voxel (the best vertex alone reads
    // about 0.17 voxel short).
    const char* scene = R"(
[mill]
gcode = "prog.nc"
part = "plate"
voxel = 0.05
tolerance = 0.1
[mill.stock]
box = { min = [0, 0, -1], max = [6, 6, 0.5] }
[[tool]]
number = 1
type = "ball"
diameter = 6
flute_length = 10
shank_length = 30
holder_diameter = 30
holder_length = 40
[[csg]]
name = "plate"
tree = { primitive = "box", min = [0, 0, -1], max = [6, 6, 0] }
)";
    std::string program = "G21 G90\nT1 M6\nG0 Z5\n";
    for (int pass = 0; pass <= 3; ++pass)
        program += "G0 X-4 Y" + std::to_string(2 * pass) + "\nG1 Z0 F800\nG1 X10\nG0 Z5\n";
    program += "M30\n";
    const auto j = job_with(program, {}, scene);
    const MillRun run = quiet_run(j->job);
    const double R = 3.0, s = 2.0, cusp = R - std::sqrt(R * R - s * s / 4), h = 0.05;
    double vertex_max = 0.0;
    for (float t : run.verify.vertex_thickness)
        if (std::isfinite(t)) vertex_max = std::max(vertex_max, double(t));
    std::printf("[ figure ] scallop cusp %.5f mm: reported maximum %.5f (%.3f voxel off), best vertex %.5f (%.3f voxel off)\n", cusp,
                run.verify.max_thickness, (run.verify.max_thickness - cusp) / h, vertex_max, (vertex_max - cusp) / h);
    EXPECT_NEAR(run.verify.max_thickness, cusp, 0.1 * h);
    EXPECT_GT(cusp - vertex_max, 0.1 * h) << "the vertices alone should miss the cusp (else the test could not fail)";
    EXPECT_EQ(run.verify.gouge_regions, 0u);
    EXPECT_LT(run.verify.max_gouge_depth, 0.1 * h);
}
