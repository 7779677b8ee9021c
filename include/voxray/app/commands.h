// The CLI's subcommands. Each lives in its own src/app/cmd_<name>.cpp and registers itself on
// the root CLI11 app; its action runs after parsing and returns the process exit code.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI { class App; }

namespace voxray::app {

struct Command {
    CLI::App* sub = nullptr;
    std::function<int()> run;
};

// Options every subcommand understands.
struct GlobalOptions {
    bool quiet = false;  // no progress output
    bool json = false;   // machine-readable result on stdout
};

Command add_render_command(CLI::App& root, GlobalOptions& global);
Command add_info_command(CLI::App& root, GlobalOptions& global);
Command add_make_phantom_command(CLI::App& root, GlobalOptions& global);
Command add_sweep_command(CLI::App& root, GlobalOptions& global);
Command add_voxelize_command(CLI::App& root, GlobalOptions& global);
Command add_mesh_command(CLI::App& root, GlobalOptions& global);
Command add_compare_command(CLI::App& root, GlobalOptions& global);
Command add_post_command(CLI::App& root, GlobalOptions& global);
Command add_mill_command(CLI::App& root, GlobalOptions& global);
Command add_porosity_command(CLI::App& root, GlobalOptions& global);
Command add_thickness_command(CLI::App& root, GlobalOptions& global);
Command add_scene_command(CLI::App& root, GlobalOptions& global);

}  // namespace voxray::app
