// The camera options of `linework render` (--size --eye --target --up --fov
// --ortho --camera --near --left-handed), for the subcommands that must see
// the same camera as render does.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "linework/linework.hpp"

namespace lwcli {

struct ViewArgs {
    std::string size, eye, target, up;
    double fov = 0, ortho = 0, near = 0;
    int camera = 0;
    bool left_handed = false;
};

// Adds the options to `app`, with render's names, checks and help.
void add_view_options(CLI::App& app, ViewArgs& a);
// The request those options make (only the options given); throws UsageError.
lw::ViewRequest view_request(const ViewArgs& a, const CLI::App& app);

// "X,Y,Z" and "X,Y": finite numbers, else UsageError naming `what`.
lw::dvec3 parse_point3(const std::string& what, const std::string& text);
lw::dvec2 parse_point2(const std::string& what, const std::string& text);

}  // namespace lwcli
