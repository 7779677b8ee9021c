// What `voxray porosity` writes into its report folder:
//   report.html    one self-contained page: verdict, summary, pore-size histogram, the largest
//                  pores and inclusions, and a volume render of them coloured by size inside
//                  the translucent part (multifield classification: opacity from a
//                  part/defect occupancy volume, colour from the defect-size field);
//   report.json    every figure (also what --json prints);
//   pores.csv      one row per counted pore and inclusion;
//   pore_size.nrrd the size field the render's colour reads (downsampled to <= 160 per axis);
//   render.png     the volume render.
// Each file is written to a temporary and renamed, so a failed run leaves no half file.
#pragma once

#include <string>
#include <vector>

#include "voxray/analysis/porosity/porosity.h"
#include "voxray/report/report_render.h"

namespace voxray {

struct PorosityReportInputs {
    std::string volume_path;
    std::string command_line;
    PorosityOptions options;
    double value_slope = 1, value_intercept = 0;  // stored -> the file's units, for thresholds shown
    int render_width = 640, render_height = 480;
    report::ReportRender render;
    bool renders = true;
    bool quiet = true;
};

struct PorosityReportFiles {
    std::vector<std::string> written;
    double render_seconds = 0, write_seconds = 0;
};

PorosityReportFiles write_porosity_report(const PorosityResult& result, const Volume& volume, const PorosityReportInputs& inputs,
                                          const std::string& dir);

std::string porosity_json(const PorosityResult& result, const PorosityReportInputs& inputs);

}  // namespace voxray
