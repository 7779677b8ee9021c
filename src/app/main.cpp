// voxray: the command-line front end. Each subcommand is registered from its own file
// (include/voxray/app/commands.h); errors print one clear line and exit non-zero.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "voxray/app/commands.h"
#include "voxray/core/error.h"
#include "voxray/distributed/ranks.h"

namespace {

// An error ends the whole MPI job: the other ranks may be waiting for this one.
int fail(const char* what) {
    const voxray::Ranks& ranks = voxray::Ranks::world();
    if (ranks.distributed()) {
        std::fprintf(stderr, "voxray: error (%s): %s\n", ranks.label().c_str(), what);
        voxray::Ranks::abort_job(1);
    }
    std::fprintf(stderr, "voxray: error: %s\n", what);
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace voxray::app;
    // Under mpirun, this process is one rank of the job (distributed/ranks.h).
    voxray::Ranks::start(argc, argv);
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
        const int rc = app.exit(e);
        voxray::Ranks::stop();  // every rank parses the same line: all end here
        return rc;
    }
    try {
        for (const Command& c : commands)
            if (c.sub->parsed()) {
                // Only `render` and `sweep` share their work over the ranks of an MPI job; any
                // other command runs on rank 0 alone, so that N copies do not all write the same files.
                const voxray::Ranks& ranks = voxray::Ranks::world();
                const bool shared = c.sub->get_name() == "render" || c.sub->get_name() == "sweep";
                if (ranks.distributed() && !shared) {
                    if (!ranks.root()) {
                        voxray::Ranks::stop();
                        return 0;
                    }
                    std::fprintf(stderr, "voxray: %s runs on rank 0 alone (only render and sweep are shared over MPI ranks)\n",
                                 c.sub->get_name().c_str());
                }
                const int rc = c.run();
                voxray::Ranks::stop();
                return rc;
            }
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    return 1;
}
