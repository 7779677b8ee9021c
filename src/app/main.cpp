// voxray: the command-line front end. Each subcommand is registered from its own file
// (include/voxray/app/commands.h); errors print one clear line and exit non-zero.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "voxray/app/commands.h"
#include "voxray/core/error.h"

int main(int argc, char** argv) {
    using namespace voxray::app;
    CLI::App app{"voxray " VOXRAY_VERSION
                 " - a CPU ray tracer for voxel data with surfaces, that measures what it shows"};
    app.set_version_flag("--version", "voxray " VOXRAY_VERSION);
    app.require_subcommand(1);
    GlobalOptions global;
    std::vector<Command> commands = {
        add_render_command(app, global),
        add_info_command(app, global),
        add_make_phantom_command(app, global),
        add_sweep_command(app, global),
        add_voxelize_command(app, global),
        add_mesh_command(app, global),
        add_compare_command(app, global),
        add_post_command(app, global),
        add_mill_command(app, global),
        add_porosity_command(app, global),
        add_thickness_command(app, global),
        add_scene_command(app, global),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        for (const Command& c : commands)
            if (c.sub->parsed()) return c.run();
    } catch (const voxray::Error& e) {
        std::fprintf(stderr, "voxray: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "voxray: error: %s\n", e.what());
        return 1;
    }
    return 1;
}
