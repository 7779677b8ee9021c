// What `voxray mill` writes into its output folder (issue 8 "Output"):
//   stock.nrrd      f32, the remaining stock's signed distance (mm, negative in material, +-band)
//   residue.nrrd    f32, the residue solid's signed distance (mm, negative inside residue)
//   thickness.nrrd  f32, the residue layer's thickness through each residue voxel (mm)
//   labels.nrrd     u8, verify.h's Label per voxel (air, part, residue, gouge, uncut stock)
//   part-thickness.ply  the part's surface with the residue thickness per vertex (`thickness`,
//                   mm; negative = gouge depth)
//   part.png, residue.png  the oblique renders of the report, as files
//   report.json     the figures below, machine-readable
//   report.html     self-contained: verdict, summary, events and regions with their G-code
//                   lines, the thickness histogram, renders of the part coloured by thickness
//                   with the residue drawn as a volume coloured by thickness
// Every file is written to a temporary and renamed (a failed run never leaves half a file).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "voxray/mill/simulate/mill_run.h"
#include "voxray/report/report_render.h"

namespace voxray::mill {

struct MillReportOptions {
    std::string command_line;
    int render_width = 480, render_height = 360;
    bool renders = true;  // report.html without renders when false (tests, quick runs)
    report::ReportRender render;  // ray caster (default) or path tracer for the renders
    bool quiet = true;
};

// Passes when no gouge region, no collision and no rapid cut was found.
bool mill_passes(const MillRun& run);

nlohmann::json mill_json(const MillJob& job, const MillRun& run);

// Writes the files into `dir` (created if missing).
void write_mill_outputs(const MillJob& job, const MillRun& run, const std::string& dir, const MillReportOptions& options);

}  // namespace voxray::mill
