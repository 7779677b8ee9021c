// voxray scene FILE [-o scene.toml]: the automatic scene voxray render FILE draws for a volume or
// a mesh (scene/auto_scene.h), as commented TOML to edit; on stdout without -o.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "dicom_options.h"
#include "voxray/app/commands.h"
#include "voxray/core/atomic_file.h"
#include "voxray/core/error.h"
#include "voxray/scene/auto_scene.h"
#include "voxray/volume/io/read_volume.h"

namespace voxray::app {

namespace {

struct SceneArgs {
    std::string input, output;
    double max_memory_gib = 16.0;
    bool path = false;
    DicomArgs dicom;  // --series, --dicom-resample
};

int run_scene_command(const SceneArgs& a, const GlobalOptions& global) {
    const InputKind kind = input_kind(a.input);
    if (kind == InputKind::scene) throw Error(a.input + " is a scene already: voxray scene makes one for a volume or a mesh");
    const std::string dir = a.output.empty() ? "" : std::filesystem::path(a.output).parent_path().string();
    const AutoRender integrator = a.path ? AutoRender::path : AutoRender::ray_cast;
    std::string text;
    if (kind == InputKind::volume) {
        VolumeReadOptions ro;
        ro.memory_cap_bytes = uint64_t(a.max_memory_gib * double(uint64_t(1) << 30));
        apply_dicom_options(a.dicom, ro, global.quiet);
        text = auto_volume_scene(a.input, read_volume(a.input, ro), dir, integrator);
    } else {
        text = auto_mesh_scene(a.input, dir, integrator);
    }
    if (a.output.empty()) {
        std::cout << text;
        return 0;
    }
    if (!dir.empty()) std::filesystem::create_directories(dir);
    write_text_atomically(a.output, text);
    if (!global.quiet) std::fprintf(stderr, "voxray: wrote %s (render it with voxray render %s)\n", a.output.c_str(), a.output.c_str());
    return 0;
}

}  // namespace

Command add_scene_command(CLI::App& root, GlobalOptions& global) {
    auto a = std::make_shared<SceneArgs>();
    CLI::App* sub = root.add_subcommand("scene", "Write the automatic scene for a volume or a mesh as TOML to edit");
    sub->add_option("input", a->input, "Volume (NRRD, MetaImage, NIfTI, TIFF, OpenVDB, a DICOM folder) or mesh (STL, OBJ, PLY, 3MF)")
        ->required()
        ->check(CLI::ExistingPath);
    add_dicom_options(sub, a->dicom);
    sub->add_option("-o,--output", a->output, "Scene file to write (default: stdout)");
    sub->add_flag("--path", a->path, "The scene for the path tracer (voxray render FILE --mode path)");
    sub->add_option("--max-memory", a->max_memory_gib, "Refuse volumes larger than this many GiB")->capture_default_str();
    sub->add_flag("-q,--quiet", global.quiet, "No output unless there is an error");
    return Command{sub, [a, &global] { return run_scene_command(*a, global); }};
}

}  // namespace voxray::app
