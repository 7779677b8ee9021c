// What `voxray compare` writes into its report folder:
//   report.html    one self-contained page: verdict, statistics, deviation histogram with the
//                  tolerance band, the mesh coloured by signed deviation from three views, the
//                  mesh over the semi-transparent volume, the worst regions;
//   report.json    every figure (distances also as a fraction of the bounding-box diagonal);
//   samples.csv.gz with --samples-csv: the samples (direction, position, signed distance,
//                  triangle, area, no data), gzip-compressed, bounded;
//   deviation.ply  the mesh with its per-vertex signed deviation as a float property;
//   *.png          the renders.
// Each file is written to a temporary and renamed, so a failed run leaves no half file.
#pragma once

#include <string>
#include <vector>

#include "voxray/analysis/compare/compare.h"
#include "voxray/report/report_render.h"

namespace voxray {

struct CompareReportInputs {
    std::string volume_path, mesh_path;
    std::string command_line;
    CompareOptions options;
    std::string mesh_units = "mm", mesh_space = "lps";
    int render_width = 480, render_height = 360;
    report::ReportRender render;  // ray caster (default) or path tracer for the views
    // samples.csv.gz on request only (--samples-csv): a CT compare has millions of samples, and
    // the report folder should stay small by default. At most this many rows per direction
    // (an even subsample beyond).
    bool samples_csv = false;
    size_t samples_csv_max_rows = 1000000;
    std::string save_transform;   // where --save-transform wrote the alignment (for the page), or empty
    bool quiet = true;
};

struct CompareReportFiles {
    std::vector<std::string> written;  // paths, in the order written
    double render_seconds = 0, write_seconds = 0;
};

// `volume` is moved into the hybrid render's scene (the last step), so a large scan is not
// copied; the caller must not need it afterwards.
CompareReportFiles write_compare_report(const CompareResult& result, Volume&& volume, const CompareReportInputs& inputs,
                                        const std::string& dir);

// The report's JSON (also what --json prints).
std::string compare_json(const CompareResult& result, const CompareReportInputs& inputs);

}  // namespace voxray
