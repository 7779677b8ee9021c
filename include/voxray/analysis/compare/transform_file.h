// Alignment files for `voxray compare --initial-transform FILE` and `--save-transform FILE`.
// Every matrix here is the motion applied to the mesh in the volume's world (LPS, mm, after
// --mesh-units/--mesh-scale/--mesh-space): p_world = M p_mesh.
//   plain text   4 rows of 4 numbers (or 3 rows: the affine part, the last row taken as
//                0 0 0 1), separated by spaces, tabs or commas; '#' starts a comment. The last
//                row must be 0 0 0 1.
//   ITK / Slicer "#Insight Transform File V1.0" text (.tfm, .txt): AffineTransform,
//                MatrixOffsetTransformBase, Euler3DTransform, VersorRigid3DTransform or
//                Similarity3DTransform (_double_3_3 or _float_3_3), in LPS as Slicer writes
//                them. ITK's transform maps the fixed image's points into the moving one's (the
//                resampling direction), so for a mesh registered (moving) onto the scan (fixed)
//                the mesh's motion is its inverse: that is what is read, and written.
// Errors cite file:line:col.
#pragma once

#include <string>

#include "voxray/core/math.h"

namespace voxray {

Mat4d parse_transform_text(const std::string& text, const std::string& name);
Mat4d read_transform_file(const std::string& path);

// ITK text when the path ends in .tfm, else the plain 4x4 (both with a comment saying what
// the matrix means); written atomically.
std::string transform_file_text(const Mat4d& mesh_motion, bool itk, const std::string& comment = "");
void write_transform_file(const std::string& path, const Mat4d& mesh_motion, const std::string& comment = "");

}  // namespace voxray
