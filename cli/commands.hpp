// The subcommands of the linework command, one file each. Each add_*
// function adds its subcommand to the app and returns what runs it when it
// was the one parsed: an exit status (0 success, 1 failure, 2 usage error).
#pragma once

#include <functional>
#include <stdexcept>

#include <CLI/CLI.hpp>

namespace lwcli {

// Thrown for a usage mistake found after parsing: exit status 2, one line.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

Command add_render_command(CLI::App& app);  // render_command.cpp
Command add_diff_command(CLI::App& app);    // diff_command.cpp
Command add_explain_command(CLI::App& app); // explain_command.cpp
Command add_sheet_command(CLI::App& app);   // sheet_command.cpp

// Tunes malloc for one batch job before anything is allocated (huge_pages.cpp).
void setup_memory();

}  // namespace lwcli
