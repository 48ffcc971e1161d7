// linework sheet INPUT -o SHEET.svg|SHEET.pdf [--views LIST] [--projection
// third-angle|first-angle] [--paper SIZE] [--scale 1:N|N:1|fit]
// [--hidden dashed|all|none] [--units m|cm|mm|in] [--title TEXT]: a drawing
// sheet of standard views.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "view_options.hpp"
#include "linework/linework.hpp"
#include "linework/sheet.hpp"

namespace {

using lwcli::UsageError;

struct SheetArgs {
    std::string input, output, views = "front,top,right,iso", projection = "third-angle", paper = "A4",
                scale = "fit", hidden = "dashed", title, units = "m";
    int hidden_levels = 0;
    double crease = 30;
    lwcli::IntersectionArgs intersections;
    int threads = 0;
    bool stats = false;
};

std::string lower_extension(const std::string& path) {
    const auto dot = path.find_last_of('.'), slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// The file name without its directories: the default title.
std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

int run_sheet(const SheetArgs& a, const CLI::App& cmd) {
    using Clock = std::chrono::steady_clock;
    // Everything typed is checked before any work starts.
    const std::string ext = lower_extension(a.output);
    if (ext != "svg" && ext != "pdf") throw UsageError("-o " + a.output + ": cannot tell the format (use a .svg or .pdf name)");
    lw::SheetRequest req;
    req.views.clear();
    std::stringstream list(a.views);
    static const std::vector<std::string> known{"front", "back",  "left", "right",    "top",
                                                "bottom", "iso", "dimetric", "trimetric"};
    for (std::string v; std::getline(list, v, ',');) {
        if (std::find(known.begin(), known.end(), v) == known.end())
            throw UsageError("--views: no view '" + v + "' (front, back, left, right, top, bottom, iso, dimetric, trimetric)");
        if (std::find(req.views.begin(), req.views.end(), v) != req.views.end())
            throw UsageError("--views: " + v + " is given twice");
        req.views.push_back(v);
    }
    if (req.views.empty()) throw UsageError("--views: no views given");
    req.first_angle = a.projection == "first-angle";
    try {
        lw::parse_paper(a.paper, req.paper_w_mm, req.paper_h_mm);
        req.scale = lw::parse_scale(a.scale);
    } catch (const lw::Error& e) {
        throw UsageError(e.what());
    }
    req.hidden = a.hidden != "none";
    req.hidden_pictorial = a.hidden == "all";
    req.hidden_levels = a.hidden_levels;
    req.unit_mm = a.units == "m" ? 1000.0 : a.units == "cm" ? 10.0 : a.units == "mm" ? 1.0 : 25.4;
    req.title = cmd.count("--title") ? a.title : base_name(a.input);
    req.render.crease_deg = a.crease;
    lwcli::apply_intersection_options(a.intersections, req.render);
    req.render.threads = a.threads;

    const auto t0 = Clock::now();
    const lw::Scene scene = lw::load_gltf(a.input, a.threads);
    for (const std::string& n : scene.notes) std::cerr << "linework: note: " << n << "\n";
    const lw::Sheet sheet = lw::make_sheet(scene, req);
    for (const std::string& n : sheet.notes) std::cerr << "linework: note: " << n << "\n";
    // Made in memory, then written atomically.
    lw::write_file_atomic(a.output, ext == "svg" ? lw::sheet_svg(sheet) : lw::sheet_pdf(sheet));
    if (a.stats) {
        std::fprintf(stderr, "sheet %gx%g mm, scale %s, %s\n", sheet.width_mm, sheet.height_mm,
                     sheet.scale.text().c_str(), req.first_angle ? "first angle" : "third angle");
        for (const lw::SheetView& v : sheet.views)
            std::fprintf(stderr, "  %-9s centre %.3f,%.3f mm  size %.3fx%.3f mm  render %dx%d px  lines %zu\n",
                         v.name.c_str(), v.centre.x, v.centre.y, 2 * v.half.x, 2 * v.half.y, v.camera.width,
                         v.camera.height, v.lines);
        std::fprintf(stderr, "total %.3f s\n", std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return 0;
}

}  // namespace

lwcli::Command lwcli::add_sheet_command(CLI::App& app) {
    auto a = std::make_shared<SheetArgs>();
    CLI::App* s = app.add_subcommand("sheet", "a drawing sheet of standard views (SVG or PDF, in mm)");
    s->add_option("input", a->input, "glTF file (.gltf or .glb)")->required();
    s->add_option("-o,--output", a->output, "the sheet, .svg or .pdf")->required();
    s->add_option("--views", a->views,
                  "comma-separated views (default front,top,right,iso): front, back, left, right, top,\n"
                  "bottom, iso, dimetric, trimetric");
    s->add_option("--projection", a->projection, "third-angle (default) or first-angle")
        ->check(CLI::IsMember({"third-angle", "first-angle"}));
    s->add_option("--paper", a->paper, "A4 (default), A3, A2, A5, letter, legal, tabloid (landscape unless -portrait) or WxHmm");
    s->add_option("--scale", a->scale, "1:N, N:1 or fit (default: the largest standard scale that fits)");
    s->add_option("--hidden", a->hidden,
                  "dashed (default: hidden lines dashed in the principal views, none in iso, dimetric,\n"
                  "trimetric), all (dashed in every view) or none")
        ->check(CLI::IsMember({"dashed", "all", "none"}));
    s->add_option("--hidden-levels", a->hidden_levels,
                  "only hidden lines behind at most N surfaces (occlusion levels; 1: just behind the\n"
                  "visible faces, clearer for assemblies); 0 (default): every hidden line")
        ->check(CLI::Range(0, 1000));
    s->add_option("--units", a->units, "what one scene unit is: m (default, as glTF says), cm, mm or in")
        ->check(CLI::IsMember({"m", "cm", "mm", "in"}));
    s->add_option("--title", a->title, "title in the title block (default: the input's file name)");
    s->add_option("--crease", a->crease, "crease angle in degrees (default 30)")->check(CLI::Range(0.0, 180.0));
    lwcli::add_intersection_options(*s, a->intersections);  // --intersections --no-intersections --intersection-angle
    s->add_option("--threads", a->threads, "worker threads (default 0: all cores); output is the same for any N")
        ->check(CLI::Range(0, 256));
    s->add_flag("--stats", a->stats, "print the scale, each view's place and size, and the time on stderr");
    return {s, [a, s] { return run_sheet(*a, *s); }};
}
