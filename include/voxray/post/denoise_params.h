// The [[post]] filter = "denoise" parameters (docs/denoising.md), apart from the kernel so that
// PostStep (and with it SceneDesc) can hold them without the filter code.
#pragma once

namespace voxray {

struct DenoiseParams {
    int iterations = 5;             // a-trous passes at steps 1, 2, 4, ...: a footprint of 4 * 2^iterations + 1
    double sigma_luminance = 4.0;   // the luminance edge-stop, in standard deviations of the noise (SVGF's sigma_l)
    double sigma_normal = 0.6;      // the normal edge-stop: exp(-|n_p - n_q|^2 / sigma_normal^2)
    double sigma_albedo = 0.3;      // the albedo edge-stop: exp(-|a_p - a_q|^2 / sigma_albedo^2)
    // Filter colour / albedo (the lighting) and multiply the albedo back after (SVGF). Off by
    // default: a volume's albedo feature is noisy (a sample that scatters nowhere adds 0), and
    // dividing by it costs more than it gains on the CT scenes (docs/denoising.md).
    bool demodulate = false;
};

}  // namespace voxray
