// What `voxray thickness` writes into its report folder:
//   report.html    one self-contained page: verdict against --min-wall, statistics of both
//                  methods, the thickness histogram with the min-wall band, the surface coloured
//                  by thickness from four views (thinner than min wall in red), the thin regions;
//   report.json    every figure (also what --json prints);
//   thickness.csv  a bounded sample of the face points (at most csv_rows, evenly strided):
//                  position, normal, both thicknesses, the area each stands for;
//   regions.csv    the thin regions: area, minimum thickness and where, centre;
//   thickness.ply  the surface with per-vertex float properties thickness (the chosen method),
//                  ray_thickness and sphere_thickness (NaN where not measured);
//   *.png          the renders.
// Each file is written to a temporary and renamed, so a failed run leaves no half file.
#pragma once

#include <string>
#include <vector>

#include "voxray/analysis/thickness/thickness.h"
#include "voxray/report/report_render.h"

namespace voxray {

struct ThicknessReportInputs {
    std::string input_path;       // the mesh or the volume
    std::string command_line;
    ThicknessOptions options;
    double value_slope = 1.0, value_intercept = 0.0;  // volumes: stored -> file units, for the iso value
    int render_width = 480, render_height = 360;
    report::ReportRender render;
    size_t csv_rows = 10000;
    bool quiet = true;
};

struct ThicknessReportFiles {
    std::vector<std::string> written;
    double render_seconds = 0, write_seconds = 0;
};

ThicknessReportFiles write_thickness_report(const ThicknessResult& result, const ThicknessReportInputs& inputs,
                                            const std::string& dir);

std::string thickness_json(const ThicknessResult& result, const ThicknessReportInputs& inputs);

}  // namespace voxray
