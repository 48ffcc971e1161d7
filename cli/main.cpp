// linework: the command line over the rasterizer library.
// Exit status everywhere: 0 success, 1 failure, 2 usage error (one line on stderr).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "linework/linework.hpp"

int main(int argc, char** argv) {
    lwcli::setup_memory();  // one heap on huge pages (huge_pages.cpp)
    CLI::App app{"linework: exact hidden-line drawings of glTF 2.0 scenes (SVG, PNG, JSON)", "linework"};
    app.set_version_flag("--version", std::string("linework ") + lw::kVersion);
    // The loader's caps (rasterizer/accessor.hpp): a file claiming more is refused before allocating.
    app.footer("Input limits: files up to 4 GiB; at most 2^28 elements an accessor and 2^28 Draco vertices or\n"
               "triangles a file; at most 2^26 vertices, triangles or lines placed (all instances together);\n"
               "EXT_meshopt_compression views decode to at most 4 GiB in all; world coordinates within 1e100.\n"
               "A file claiming more is refused, naming the object, before anything that size is allocated.");
    app.require_subcommand(1);
    // One line a subcommand.
    std::vector<lwcli::Command> commands;
    commands.push_back(lwcli::add_render_command(app));
    commands.push_back(lwcli::add_diff_command(app));
    commands.push_back(lwcli::add_explain_command(app));
    commands.push_back(lwcli::add_sheet_command(app));
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "linework: usage error: " << e.what() << " (see linework --help)\n";
        return 2;
    }
    try {
        for (const lwcli::Command& c : commands)
            if (c.app->parsed()) return c.run();
    } catch (const lwcli::UsageError& e) {
        std::cerr << "linework: usage error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "linework: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
