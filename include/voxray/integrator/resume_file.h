// A path-traced render's resume state inside its EXR (docs/path-tracing.md, "Interrupt and
// resume"): a second part, "voxray.resume", after the image. Per pixel it holds, bit for bit,
// the two half buffers' double sums (each as two uint32 words), their sample counts, the
// denoiser features' sums, the adaptive state and the first pass's AOVs; its header holds the pass size, passes, time, the
// adaptive target and the scene's fingerprint (scene/scene_fingerprint.h). Any EXR viewer
// shows the image part and ignores this one.
#pragma once

#include <string>

#include "voxray/film/image_output.h"
#include "voxray/integrator/progressive.h"
#include "voxray/scene/scene_fingerprint.h"

namespace voxray {

inline constexpr const char* kResumePartName = "voxray.resume";

ExrDataPart resume_part(const ProgressiveState& state, const SceneFingerprint& scene);

// The header attributes of the image part a path-traced EXR carries, for people and tools:
// voxray:spp, voxray:passes, voxray:error_estimate, voxray:complete.
std::vector<std::pair<std::string, std::string>> resume_summary(const ProgressiveState& state, double error_estimate,
                                                                bool complete);

// Reads the state back for a film of `width` x `height` with `aov_words` AOV words per pixel
// and, with `features`, the denoiser's albedo and normal sums.
// Throws voxray::Error "path: ..." for a file that cannot be read (missing, truncated), one
// without voxray's resume part (a foreign EXR, or a display image), one of another size, and
// one made from another scene (naming what differs from `scene`).
ProgressiveState read_resume_state(const std::string& path, const SceneFingerprint& scene, int width, int height,
                                   int aov_words, bool features);

}  // namespace voxray
