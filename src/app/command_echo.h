// The command line a report prints (what was run, to run it again): the subcommand's given
// options in their long form, flags bare, leaving out what does not change the result.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace voxray::app {

// Appends "--name value" (or "--name" for a flag) for every option `sub` was given, except
// --output, --help, --json and --quiet.
inline void append_given_options(const CLI::App& sub, std::vector<std::string>& argv) {
    for (const CLI::Option* opt : sub.get_options())
        if (opt->count() && !opt->get_lnames().empty()) {
            const std::string n = opt->get_lnames()[0];
            if (n == "output" || n == "help" || n == "json" || n == "quiet") continue;
            argv.push_back("--" + n);
            if (opt->get_expected_min() != 0) argv.push_back(opt->as<std::string>());  // not after a flag
        }
}

}  // namespace voxray::app
