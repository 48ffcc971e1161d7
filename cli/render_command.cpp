// linework render INPUT -o OUT.svg [-o OUT.png ...] [--json OUT.json] [options]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "view_options.hpp"
#include "linework/linework.hpp"
#include "linework/shade.hpp"

namespace {

using lwcli::UsageError;

std::string extension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

struct RenderArgs {
    std::string input, json, edges = "feature", hidden = "none", background = "white", shade = "none";
    lwcli::ViewArgs view;
    std::vector<std::string> outputs, kind_styles;
    std::string annotate;  // --annotate: overlay layers ("" with the flag: all)
    std::string style_file, paper, order = "2opt", levels;
    double margin = 10, simplify = 0;
    bool plot = false, no_chain = false;
    double crease = 30, stroke = 1.5;
    lwcli::IntersectionArgs intersections;
    int threads = 0, stage = 4;
    bool brute = false, stats = false;
};

// "--levels A..B", "A.." (A and more) or "N" (N alone) -> min and max level.
void parse_levels(const std::string& text, lw::RenderOptions& opt) {
    constexpr int kMost = 1000;  // "A..": every level up to this many surfaces
    auto number = [&](const std::string& t) {
        if (t.empty() || t.size() > 4 || t.find_first_not_of("0123456789") != std::string::npos)
            throw UsageError("--levels wants A..B, A.. or N (occlusion levels, 0 = visible), not '" + text + "'");
        return std::stoi(t);
    };
    const auto dots = text.find("..");
    opt.min_level = number(text.substr(0, dots));
    opt.max_level = dots == std::string::npos ? opt.min_level
                  : dots + 2 == text.size()   ? kMost
                                              : number(text.substr(dots + 2));
    if (opt.max_level < opt.min_level) throw UsageError("--levels " + text + ": the last level is below the first");
}

void print_stats(const lw::RenderStats& s, double load_s, double write_s) {
    std::fprintf(stderr,
                 "load        %8.3f s  triangles %zu, welded vertices %zu\n"
                 "edges       %8.3f s  edges %zu (boundary %zu, nonmanifold %zu, silhouette %zu, crease %zu,"
                 " line %zu, intersection %zu, wire %zu), T-junction/crack pairs %zu, boundaries inside a surface %zu, drawn %zu\n"
                 "intersect   %8.3f s  intersection segments %zu (found beside edges and the occluder index: times overlap)\n"
                 "clip        %8.3f s  drawn edges in view %zu, outline edges %zu\n"
                 "index       %8.3f s  occluder and outline grids\n"
                 "split+rays  %8.3f s  edges wholly under nearer faces %zu (not split), crossings %zu (and %zu behind, not cut), pierces %zu,"
                 " touch cuts %zu, pieces %zu, rays %zu\n"
                 "output      %8.3f s  polylines %zu, points %zu; lines shortened or dropped as duplicate strokes %zu\n",
                 load_s, s.triangles, s.vertices, s.seconds_edges, s.edges, s.by_kind[0], s.by_kind[1],
                 s.by_kind[2], s.by_kind[3], s.by_kind[4], s.by_kind[5], s.by_kind[6], s.paired_tjunctions, s.in_face_edges,
                 s.drawn_edges, s.seconds_intersections, s.intersection_segments, s.seconds_clip,
                 s.drawn_in_view, s.outline_edges, s.seconds_index, s.seconds_split_visibility, s.hidden_whole, s.crossings,
                 s.crossings_behind, s.pierces, s.band_cuts, s.pieces, s.rays,
                 write_s, s.polylines, s.points, s.duplicate_lines);
}

// "[hidden:]KIND=COLOR[,WIDTH]" -> that kind's colour and width, visible or hidden.
void apply_kind_style(const std::string& spec, lw::Style& style) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos) throw UsageError("--kind-style wants [hidden:]KIND=COLOR[,WIDTH], not '" + spec + "'");
    std::string kind = spec.substr(0, eq), value = spec.substr(eq + 1);
    const bool hidden = kind.rfind("hidden:", 0) == 0;
    if (hidden) kind = kind.substr(7);
    int index = -1;
    for (int k = 0; k < 7; ++k)
        if (kind == lw::kind_name(lw::EdgeKind(k))) index = k;
    if (index < 0) throw UsageError("--kind-style: no edge kind '" + kind + "' (boundary, nonmanifold, silhouette, crease, line, intersection, wire)");
    lw::KindStyle& ks = (hidden ? style.hidden_kind : style.visible_kind)[index];
    const auto comma = value.find(',');
    try {
        ks.color = lw::parse_color(value.substr(0, comma));
    } catch (const lw::Error& e) {
        throw UsageError(std::string("--kind-style: ") + e.what());
    }
    if (comma != std::string::npos) {
        char* end = nullptr;
        const std::string w = value.substr(comma + 1);
        const double width = std::strtod(w.c_str(), &end);
        if (end == w.c_str() || *end != '\0' || !(width > 0.0 && width <= 100.0))
            throw UsageError("--kind-style: width must be a number of pixels in (0, 100], not '" + w + "'");
        ks.width_px = width;
    }
}

int run_render(const RenderArgs& a, const CLI::App& cmd) {
    using Clock = std::chrono::steady_clock;
    auto given = [&](const char* name) { return cmd.count(name) > 0; };
    // Everything the user typed is checked before any work starts.
    const lw::ViewRequest view = lwcli::view_request(a.view, cmd);
    if (a.outputs.empty() && a.json.empty()) throw UsageError("nothing to write: give -o OUT.svg|OUT.png or --json OUT.json");
    for (const std::string& o : a.outputs)
        if (extension(o) != "svg" && extension(o) != "png")
            throw UsageError("-o " + o + ": cannot tell the format (use a .svg or .png name)");
    // Style: the pixel default or, on paper, ISO 128 in mm; then --style, --stroke, --kind-style.
    lw::Style style = given("--paper") ? lw::iso128_style() : lw::Style{};
    if (a.style_file == "iso128") style = lw::iso128_style();
    else if (!a.style_file.empty()) style = lw::read_style(a.style_file, style);
    if (given("--stroke") || (!given("--paper") && a.style_file.empty())) {
        style.stroke_px = a.stroke;
        style.hidden_stroke_px = a.stroke * (2.0 / 3.0);
        style.hidden_dash = {4.0 * style.hidden_stroke_px, 3.0 * style.hidden_stroke_px};
    }
    for (const std::string& k : a.kind_styles) apply_kind_style(k, style);
    style.plot_layers = a.plot;
    if (!given("--background") && !a.style_file.empty()) {}  // the style file's background
    else if (a.background == "none") style.background.reset();
    else {
        try {
            style.background = lw::parse_color(a.background);
        } catch (const lw::Error& e) {
            throw UsageError(std::string("--background: ") + e.what());
        }
    }
    lw::RenderOptions opt;
    opt.all_edges = a.edges == "all";
    opt.crease_deg = a.crease;
    lwcli::apply_intersection_options(a.intersections, opt);
    opt.keep_hidden = a.hidden == "dashed";
    if (given("--levels")) parse_levels(a.levels, opt);
    opt.brute = a.brute;
    opt.threads = a.threads;
    opt.stage = a.stage;
    lw::AnnotateLayers layers;
    if (given("--annotate")) {
        try {
            layers = lw::parse_annotate_layers(a.annotate.empty() ? "all" : a.annotate);
        } catch (const lw::Error& e) {
            throw UsageError(e.what());
        }
    }

    auto t0 = Clock::now();
    const lw::Scene scene = lw::load_gltf(a.input, a.threads);
    const double load_s = std::chrono::duration<double>(Clock::now() - t0).count();
    for (const std::string& n : scene.notes) std::cerr << "linework: note: " << n << "\n";
    std::vector<std::string> notes;
    const lw::Camera cam = lw::choose_camera(scene, view, &notes);
    for (const std::string& n : notes) std::cerr << "linework: note: " << n << "\n";
    // A progress line for long renders, only when stderr is a terminal.
    const auto started = Clock::now();
    bool progress_shown = false;
    if (isatty(STDERR_FILENO))
        opt.progress = [&, last = started](size_t done, size_t total) mutable {
            const auto now = Clock::now();
            if (now - started < std::chrono::seconds(1) || now - last < std::chrono::milliseconds(200)) return;
            last = now;
            progress_shown = true;
            std::fprintf(stderr, "\rlinework: hidden lines %zu/%zu edges (%.0f%%)", done, total, 100.0 * double(done) / double(total));
        };
    lw::Drawing rendered = lw::render(scene, cam, opt);
    if (progress_shown) std::fprintf(stderr, "\r\033[K");
    if (given("--paper")) {
        try {
            style.paper = lw::parse_paper(a.paper, cam.width, cam.height, a.margin);
        } catch (const lw::Error& e) {
            throw UsageError(e.what());
        }
    }
    // --plot: chained, simplified and ordered strokes (plot.cpp).
    lw::PlotStats plot_stats;
    lw::Drawing drawing = std::move(rendered);
    if (a.plot) {
        lw::PlotOptions po;
        po.chain = !a.no_chain;
        po.order = a.order == "none" ? lw::PlotOptions::Order::none
                 : a.order == "greedy" ? lw::PlotOptions::Order::greedy : lw::PlotOptions::Order::two_opt;
        // --simplify is in mm on paper, else in px.
        po.simplify_px = style.paper ? a.simplify / lw::fit_to_paper(*style.paper, cam.width, cam.height).mm_per_px : a.simplify;
        plot_stats = lw::plot_lines(drawing, po);
    }
    if (a.shade != "none") style.shade = lw::shade_image(scene, cam, lw::parse_shade_mode(a.shade), a.threads);
    const std::vector<lw::OverlayLayer> overlays =
        given("--annotate") ? lw::annotate(scene, cam, opt, layers) : std::vector<lw::OverlayLayer>{};

    t0 = Clock::now();
    // Every output is made in memory first, then each written atomically.
    std::vector<std::pair<std::string, std::string>> files;
    for (const std::string& o : a.outputs) {
        if (extension(o) == "svg") files.emplace_back(o, lw::svg_document(drawing, style, overlays));
        else {
            const std::vector<uint8_t> png = lw::png_image(drawing, style, overlays, a.threads);
            files.emplace_back(o, std::string(png.begin(), png.end()));
        }
    }
    if (!a.json.empty()) files.emplace_back(a.json, lw::json_document(drawing));
    for (const auto& [path, bytes] : files) lw::write_file_atomic(path, bytes);
    const double write_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (a.stats) print_stats(drawing.stats, load_s, write_s);
    if (a.stats && a.plot) {
        const double unit = style.paper ? lw::fit_to_paper(*style.paper, cam.width, cam.height).mm_per_px : 1.0;
        const char* u = style.paper ? "mm" : "px";
        std::fprintf(stderr,
                     "plot                  lines %zu -> strokes %zu, points %zu -> %zu; pen-up travel %.1f %s as rendered,"
                     " %.1f %s greedy, %.1f %s after 2-opt (%.2fx shorter)\n",
                     plot_stats.lines, plot_stats.strokes, plot_stats.points_before, plot_stats.points_after,
                     plot_stats.travel_before * unit, u, plot_stats.travel_greedy * unit, u, plot_stats.travel_after * unit, u,
                     plot_stats.travel_after > 0 ? plot_stats.travel_before / plot_stats.travel_after : 1.0);
    }
    return 0;
}

void add_render_options(CLI::App& r, RenderArgs& a) {
    r.add_option("input", a.input, "glTF file (.gltf or .glb)")->required();
    r.add_option("-o,--output", a.outputs, "output drawing, .svg or .png (repeatable)");
    r.add_option("--json", a.json, "write the drawing's lines as JSON (CONVENTIONS.md section 6)");
    lwcli::add_view_options(r, a.view);  // --size --eye --target --up --fov --ortho --camera --near --left-handed
    r.add_option("--edges", a.edges, "feature (default) or all (also wire edges)")
        ->check(CLI::IsMember({"feature", "all"}));
    r.add_option("--crease", a.crease, "crease angle in degrees (default 30)")->check(CLI::Range(0.0, 180.0));
    lwcli::add_intersection_options(r, a.intersections);  // --intersections --no-intersections --intersection-angle
    r.add_option("--hidden", a.hidden, "none (default) or dashed")->check(CLI::IsMember({"none", "dashed"}));
    r.add_option("--levels", a.levels,
                 "draw the pieces behind A to B surfaces (occlusion levels, Line Art's quantitative\n"
                 "invisibility): A..B, A.. or N; 0 = visible, 1..1 = hidden lines behind one face;\n"
                 "levels above 0 are drawn as hidden lines, the JSON gives each line's \"level\"");
    r.add_option("--stroke", a.stroke, "stroke width in pixels (default 1.5)")->check(CLI::Range(0.01, 100.0));
    r.add_option("--kind-style", a.kind_styles,
                 "colour and width of one edge kind: [hidden:]KIND=COLOR[,WIDTH] (repeatable),\n"
                 "e.g. --kind-style crease=#888888,0.8 --kind-style hidden:silhouette=red");
    r.add_option("--style", a.style_file,
                 "line styles from a JSON file (see README: visible/hidden colour, width, dash, per kind),\n"
                 "or iso128 (ISO 128 in mm: visible 0.5, creases and hidden 0.25, hidden dashed 3/0.75 as drawn)");
    r.add_option("--paper", a.paper,
                 "an SVG in millimetres for plotters: A4, A3, A5, A2, letter, legal, tabloid [-landscape|-portrait]\n"
                 "or WxHmm; the image fitted inside --margin; style lengths in mm (default ISO 128)");
    r.add_option("--margin", a.margin, "paper margin in mm (default 10)")->check(CLI::Range(0.0, 10000.0));
    r.add_flag("--plot", a.plot,
               "plotter-ready SVG: one Inkscape/AxiDraw layer per visibility and kind, lines chained into\n"
               "strokes and ordered for short pen-up travel (--stats prints it)");
    r.add_option("--order", a.order, "--plot stroke order: 2opt (default), greedy or none")
        ->check(CLI::IsMember({"none", "greedy", "2opt"}));
    r.add_flag("--no-chain", a.no_chain, "--plot: keep every line a stroke of its own");
    r.add_option("--simplify", a.simplify, "--plot: Douglas-Peucker tolerance (px, or mm with --paper; default 0)")
        ->check(CLI::Range(0.0, 1e6));
    r.add_option("--shade", a.shade, "faces under the lines: flat (grey, lit from the eye), white, or none (default)")
        ->check(CLI::IsMember({"flat", "white", "none"}));
    r.add_option("--background", a.background, "background colour (#rrggbb, a name) or none (default white)");
    r.add_flag("--brute", a.brute, "reference path: test every pair, no grids (slow)");
    r.add_option("--threads", a.threads, "worker threads (default 0: all cores); output is the same for any N")
        ->check(CLI::Range(0, 256));
    r.add_option("--stage", a.stage,
                 "stop after stage N: 1 frame and vertex projection (no lines), 2 projected edges without\n"
                 "hidden-line removal, 3 split pieces, 4 visibility (default)")
        ->check(CLI::Range(1, 4));
    r.add_flag("--stats", a.stats, "print per-stage times and counts on stderr");
    r.add_option("--annotate", a.annotate,
                 "overlay layers showing the notes at work: all (the flag alone) or a list of\n"
                 "vertices,axes,splits,rays,edges")
        ->expected(0, 1);
}

}  // namespace

lwcli::Command lwcli::add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* render = app.add_subcommand("render", "draw a glTF file with hidden lines removed");
    add_render_options(*render, *args);
    return {render, [args, render] { return run_render(*args, *render); }};
}
