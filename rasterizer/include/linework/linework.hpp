// linework: exact hidden-line drawings of glTF scenes.
//
// The one public header of the `rasterizer` library. The pipeline is
//
//     load_gltf -> make_camera -> render -> {svg_document, png_image, json_document}
//
// and `render()` itself names its stages (frame, project, edges, clip, split,
// visibility, merge). The math is that of shared/spec/seed-notes.md
// (problems 1-4); every choice the notes leave open is settled by
// shared/spec/CONVENTIONS.md, cited below as "conv. §N".
//
// Units: scene coordinates are glTF metres (world space, after node
// transforms); image coordinates are pixels with the origin at the top-left
// corner, x right, y down, pixel centres at half-integers (conv. §3).
// Angles in the API are degrees unless a name says otherwise.
// Precision: double throughout the geometry.
// Errors: every function that can fail throws lw::Error, whose what() is one
// line naming the file, the glTF object (a JSON pointer such as
// /meshes/0/primitives/1) and the problem. Nothing is returned half-built.
// Ownership: all types are plain values; nothing holds pointers into another.
// Thread safety: no global state; distinct calls may run concurrently.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lw {

using glm::dvec2;
using glm::dvec3;

inline constexpr const char* kVersion = "0.1.0";

// The one exception type of the library: a message fit to print as it is.
struct Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------- scene --

// A triangle of the scene: three indices into Scene::positions, all of one
// mesh instance. Never degenerate (conv. §4: triangles with two equal welded
// vertices or a zero cross product are dropped by the loader).
struct Triangle {
    uint32_t v[3];
    uint32_t instance;  // index into Scene::instances
};

// A drawn segment from a glTF LINES / LINE_STRIP / LINE_LOOP primitive
// (kind "line"; drawn, never an occluder). v[0] != v[1].
struct Segment {
    uint32_t v[2];
    uint32_t instance;
};

// One mesh on one node (conv. §4: edges come from one instance, all its
// primitives together). Its vertices are welded: two vertices of an
// instance with equal world positions (as numbers, -0.0 == +0.0) are one.
struct Instance {
    uint32_t node = 0;             // glTF node index
    uint32_t mesh = 0;             // glTF mesh index
    uint32_t first_vertex = 0;     // its vertices: positions[first_vertex ...
    uint32_t vertex_count = 0;     //                ... first_vertex + vertex_count)
    uint32_t first_triangle = 0;   // its triangles, in primitive order, then
    uint32_t triangle_count = 0;   //   triangle order within the primitive
    // World units: how far a vertex may lie from where its source put it
    // (half a quantization step of Draco data, through the node's matrix);
    // 0 for exact data. T-junction pairing allows twice this (tjunction.cpp).
    double position_error = 0.0;
};

// A camera found in the file, already placed in world space (conv. §3: the
// node looks down its local -Z with +Y up).
struct SceneCamera {
    uint32_t node = 0;             // glTF node carrying it
    uint32_t camera = 0;           // glTF camera index
    dvec3 eye{0.0};                // node's world origin
    dvec3 forward{0.0, 0.0, -1.0}; // t: node's world -Z axis (not normalized)
    dvec3 up{0.0, 1.0, 0.0};       // u: node's world +Y axis (not normalized)
    bool orthographic = false;
    double yfov_rad = 0.0;         // perspective: vertical field of view
    double ymag = 0.0;             // orthographic: half height
    double aspect_ratio = 0.0;     // perspective aspectRatio, 0 when absent
    double znear = 0.0;            // > 0 for perspective; >= 0 orthographic
};

// Everything the renderer needs of a glTF file, in world space.
struct Scene {
    std::vector<dvec3> positions;     // welded per instance; each used by some triangle or line
    std::vector<Triangle> triangles;  // instance by instance
    std::vector<Segment> lines;
    std::vector<Instance> instances;
    std::vector<SceneCamera> cameras; // depth-first scene order (conv. §3)
    std::vector<std::string> notes;   // non-fatal remarks (POINTS ignored...)
};

// Reads a .gltf (external buffers, data: URIs) or .glb and returns its
// default scene (else scene 0, else every root node). Throws lw::Error.
// `threads`: workers decoding meshes and placing instances (0: all cores);
// the scene, its notes and any error are the same for every count.
Scene load_gltf(const std::string& path, int threads = 0);

// Axis-aligned world bounding box of every triangle and line vertex.
// Empty scene: lo > hi (lo = +inf, hi = -inf).
struct Bounds {
    dvec3 lo{1e300}, hi{-1e300};
    bool empty() const { return lo.x > hi.x; }
    dvec3 center() const { return (lo + hi) * 0.5; }
    double diagonal() const;  // |hi - lo|, 0 when empty
};
Bounds scene_bounds(const Scene& scene);
Bounds instance_bounds(const Scene& scene, const Instance& inst);

// ---------------------------------------------------------------- camera --

// The camera frame of problem 1 (conv. §1). t_hat points into the scene.
struct Frame {
    dvec3 C{0.0};         // eye
    dvec3 t_hat{0.0};     // t/|t|
    dvec3 u_hat{0.0};     // u/|u|
    dvec3 e1{0.0};        // normalize(t_hat x u_hat): paper x, right
    dvec3 e2{0.0};        // e1 x t_hat: paper y, up
    dvec3 e3{0.0};        // -t_hat (right-handed) or +t_hat (left-handed)
    bool left_handed = false;
};

// Problem 1. Throws lw::Error when |t|, |u| or |t_hat x u_hat| is
// (numerically) zero: the frame is undefined.
Frame make_frame(dvec3 C, dvec3 t, dvec3 u, bool left_handed);

// A frame plus how the paper maps to the image (conv. §2, §3).
struct Camera {
    Frame frame;
    bool orthographic = false;
    double yfov_deg = 45.0;    // perspective: vertical field of view
    double ymag = 1.0;         // orthographic: half height of the view
    double near = 1e-4;        // drawn points need s >= near; > 0
    int width = 1024;          // image size in pixels
    int height = 768;
    double k = 0.0;            // pixels per paper unit (derived, conv. §3)
};

// Derives k from the image size and yfov_deg / ymag (conv. §3).
Camera make_camera(const Frame& frame, bool orthographic, double yfov_deg,
                   double ymag, double near, int width, int height);

// Problem 2: depth d = (P - C).e3, view distance s = (P - C).t_hat.
double depth(const Frame& f, dvec3 P);
double view_distance(const Frame& f, dvec3 P);
// Paper coordinates (x, y) of P: perspective divides by s (conv. §2),
// orthographic does not. Undefined for s <= 0 in perspective.
dvec2 paper(const Camera& cam, dvec3 P);
// Image pixel of P: px = W/2 + k x, py = H/2 - k y (conv. §3).
dvec2 to_pixel(const Camera& cam, dvec3 P);

// What the user asked for; choose_camera() fills the rest in as conv. 2-3
// say. Every field is optional.
struct ViewRequest {
    std::optional<dvec3> eye, target, up;  // world space
    std::optional<double> fov_deg;         // perspective vertical field of view
    std::optional<double> ortho;           // orthographic half-height (ymag)
    std::optional<double> near;            // near distance along t^, > 0
    std::optional<int> camera;             // index of the glTF camera node
    std::optional<int> width, height;      // image size in pixels
    bool left_handed = false;
    // A standard view: front, back, left, right, top, bottom (orthographic,
    // glTF +Y up, +Z front), iso, dimetric, trimetric; fitted to the scene's
    // bounding box with a margin. Empty: none.
    std::string view;
    bool fit = false;                      // fit the bounding box also for a perspective view
};

// The camera of a render: with `eye`, that view (target: the bounding-box
// centre, up: +Y, fov 45); else the file's camera number `camera` (default
// the first); with no camera at all, a three-quarter view from the front
// right, above, that fits the scene's bounding sphere. Size: the request's,
// else round(768 aspectRatio) x 768 for a glTF perspective camera with an
// aspect ratio, else 1024x768. Near: the request's, else the glTF camera's
// znear, else 1e-4 of the scene diagonal. Throws lw::Error (bad camera
// index, undefined frame). `notes` receives remarks worth printing.
Camera choose_camera(const Scene& scene, const ViewRequest& req, std::vector<std::string>* notes = nullptr);

// ----------------------------------------------------------------- render --

enum class EdgeKind : uint8_t { boundary, nonmanifold, silhouette, crease, line, intersection, wire };
const char* kind_name(EdgeKind k);  // "boundary", "nonmanifold", ...

struct RenderOptions {
    bool all_edges = false;      // --edges all: wire edges are drawn too
    double crease_deg = 30.0;    // fold above this is a crease (conv. §4)
    bool keep_hidden = false;    // also return hidden pieces (visible=false)
    // Occlusion levels (Blender Line Art's quantitative invisibility), on
    // when max_level >= 0: each piece's level is the number of surfaces
    // between the eye and it (0 visible; a cube's back edges 1, an edge
    // behind a closed box 2) and only pieces with min_level <= level <=
    // max_level are returned, with Polyline::level set; keep_hidden is then
    // ignored. Off (-1): visible pieces, and hidden ones with keep_hidden.
    int min_level = 0, max_level = -1;
    bool brute = false;          // reference path: no grids, every pair tested
    // Where two drawn lines coincide in the image, keep one (dedup.hpp);
    // false keeps both (each edge's own lines, as conv. 4-5 define them).
    bool drop_duplicates = true;
    // Boundary edges inside a surface (a face continued by another part's
    // coplanar face, a T-junction chord along a curved seam) take the kind a
    // shared edge would, usually wire (inface.hpp); false: conv. 4 alone.
    bool settle_in_face = true;
    // Intersection lines (conv. 4, kind "intersection"): where two
    // triangles that share no vertex cross (parts pushed through each other,
    // a pipe through a plate), the 3-D crossing is drawn as an edge, with
    // hidden-line removal like any other; contact within 1e-5 of the scene
    // diagonal (a box resting on a plate) is no crossing. Drawn with every
    // --edges choice; false: none.
    bool intersections = true;
    // Pairs of triangles whose planes meet at less than this angle (0 to
    // 90) give no intersection line: coaxial cylinders tessellated
    // differently (a shaft in its bore, a bolt in its hole) cross at shallow
    // angles all along their length, noise rather than a feature.
    double intersection_min_angle_deg = 20.0;
    // Also where one connected surface (triangles linked through shared
    // vertices) crosses itself. Off: only separate surfaces (parts, or
    // bodies merged into one mesh) cross; a surface through itself is a
    // modelling error, and ruling it out costs most of the stage on a smooth
    // mesh (a 1M-triangle knot: 0.57 s for no line).
    bool intersections_within_surface = false;
    int threads = 0;             // worker threads; 0: all cores. Output never depends on it.
    // Stop after stage N, to see the pipeline one step at a time:
    // 1 frame and projection of every vertex (no lines), 2 every drawn edge
    // clipped and projected (no hidden-line removal), 3 split into pieces
    // (one polyline a piece, all "visible"), 4 visibility (the drawing).
    int stage = 4;
    // Called now and then from worker threads (one call at a time) with the
    // drawn edges done so far and their total; empty: no calls.
    std::function<void(size_t done, size_t total)> progress;
};

// One output polyline: a maximal run of one edge with one visibility, in
// image pixels, clipped to [0,W]x[0,H].
struct Polyline {
    std::vector<dvec2> points;   // >= 2 points
    bool visible = true;
    EdgeKind kind = EdgeKind::wire;
    uint32_t edge = 0;           // id of the edge it came from (stable)
    int level = -1;              // occlusion level (visible == (level == 0)); -1: not counted
};

// Counts and times of one render, for --stats.
struct RenderStats {
    size_t triangles = 0, vertices = 0, edges = 0, drawn_edges = 0, drawn_in_view = 0;
    size_t paired_tjunctions = 0;  // boundary edges paired with a triangle (conv. 4)
    size_t by_kind[7] = {};
    size_t outline_edges = 0, crossings = 0, pierces = 0, pieces = 0, rays = 0;
    size_t crossings_behind = 0;  // crossings with an outline behind the edge: no cut needed
    size_t band_cuts = 0;         // cuts where a face passing in front reaches the touch tolerance
    size_t hidden_whole = 0;      // drawn edges wholly under nearer faces: neither split nor tested by rays
    size_t polylines = 0, points = 0;
    size_t in_face_edges = 0;     // boundary edges found inside a surface: wire now, not drawn
    size_t duplicate_lines = 0;   // lines shortened or dropped because another drew the same stroke
    size_t intersection_segments = 0;  // straight pieces of intersection lines (edges of kind intersection)
    double seconds_edges = 0, seconds_intersections = 0, seconds_clip = 0, seconds_index = 0,
           seconds_split_visibility = 0;  // split, rays and merge run together per edge
};

struct Drawing {
    Camera camera;
    std::vector<Polyline> lines;  // in edge id order, then along the edge
    RenderStats stats;
};

// The whole hidden-line pipeline for one camera. Deterministic.
Drawing render(const Scene& scene, const Camera& cam, const RenderOptions& opt);

// --------------------------------------------------------------- outputs --

// An RGBA colour, 8 bits a channel, straight alpha.
struct Color {
    uint8_t r = 0, g = 0, b = 0, a = 255;
};
// Parses "none", "#rgb", "#rrggbb", "#rrggbbaa" or a CSS colour name of
// the basic 16 plus a few ("white", "black", "gray", ...). Throws lw::Error.
Color parse_color(std::string_view text);

// A decoded image: RGBA, 8 bits a channel, straight alpha, rows top down.
struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4 bytes
};

// A per-kind override of a layer's stroke: an empty field keeps the layer's.
// Lengths are pixels, or millimetres on paper (Style::paper).
struct KindStyle {
    std::optional<Color> color;
    std::optional<double> width_px;             // > 0
    std::optional<std::vector<double>> dash;    // dash, gap, ...; empty vector: solid
};

// A sheet of paper for a drawing in physical units: the SVG is
// width="Wmm" height="Hmm" with a viewBox in millimetres, the image
// rectangle scaled (aspect kept) to fit inside the margins and centred,
// and every stroke length of the Style read as millimetres. A plotter
// driver draws it 1:1.
struct Paper {
    double width_mm = 210.0, height_mm = 297.0;  // > 0
    double margin_mm = 10.0;                     // >= 0, < half of each side
};
// "A4", "A3", "A5", "letter", "legal", "tabloid" (portrait sizes; a
// trailing "-landscape" or "-portrait" forces the orientation, else it
// follows the image: landscape when the image is wider than tall) or
// "WxHmm" (exactly that). Throws lw::Error.
Paper parse_paper(std::string_view text, int image_width, int image_height, double margin_mm = 10.0);
// Millimetres per pixel, and where the image's top-left corner lands, in mm.
struct PaperFit {
    double mm_per_px = 1.0;
    dvec2 origin_mm{0.0};
};
PaperFit fit_to_paper(const Paper& paper, int image_width, int image_height);

// How the drawing looks. The same Style gives the same picture in SVG and
// PNG. A layer (hidden, then visible) is drawn as one or more sublayers:
// first every line whose kind has no override, in the layer's colour and
// width, then one sublayer for each kind with an override, in EdgeKind
// order. Each sublayer is the union of its strokes: overlapping lines of
// one sublayer do not darken each other, even with a translucent colour.
struct Style {
    double stroke_px = 1.5;                 // visible stroke width
    Color visible{0, 0, 0, 255};
    Color hidden{0x80, 0x80, 0x80, 255};
    double hidden_stroke_px = 1.0;
    std::vector<double> hidden_dash{4.0, 3.0};  // px, dash then gap ...
    std::vector<double> visible_dash;           // px; empty: solid
    std::optional<Color> background = Color{255, 255, 255, 255};  // none: transparent
    // Overrides by EdgeKind (index = static_cast<int>(kind)); all empty by
    // default. Hidden lines keep the hidden dash pattern.
    KindStyle visible_kind[7];
    KindStyle hidden_kind[7];
    // --shade: an image of the image's size drawn over the background and
    // under the lines (PNG), or embedded as an <image> layer (SVG). Empty: none.
    std::optional<Image> shade;
    // Physical units (--paper): lengths above are millimetres; the SVG is in mm.
    // The PNG keeps the image size and draws the same picture scaled.
    std::optional<Paper> paper;
    // Plotter layers (--plot): instead of the two groups "hidden" and
    // "visible", one top-level Inkscape layer per visibility and kind that
    // has lines, <g id="visible-KIND" inkscape:groupmode="layer"
    // inkscape:label="N visible KIND">, N = 1 + kind index for visible
    // lines and 11 + kind index for hidden ones (stable: AxiDraw plots by N).
    bool plot_layers = false;
};

// The ISO 128 style on paper (lengths in mm): visible edges 0.5 mm
// continuous black; creases and lines 0.25 mm continuous (narrow);
// hidden edges 0.25 mm dashed, ISO 128 line type 02 (dash 12 d = 3 mm,
// gap 3 d = 0.75 mm as drawn: the pattern is 2.75, 1 since round caps add
// d to each dash); intersection lines 0.5 mm, as visible edges.
Style iso128_style();
// A style from a JSON file (or text), starting from `base`:
//   {"background": "#ffffff" | "none",
//    "visible": {"color": C, "width": W, "dash": [D, G, ...],
//                "kinds": {"crease": {"color": C, "width": W, "dash": [...]}, ...}},
//    "hidden":  {... the same ...}}
// every key optional; widths > 0, dash entries >= 0, in px (mm on paper).
// Unknown keys are errors (a typo should not pass silently). Throws lw::Error.
Style read_style(const std::string& path, const Style& base);
Style parse_style(const std::string& json_text, const std::string& name, const Style& base);

// SVG 1.1, viewBox="0 0 W H": <g id="hidden"> first, underneath (only when
// the drawing has hidden lines), then <g id="visible">; round caps and joins;
// each <polyline> has class="KIND"; a layer with per-kind overrides holds
// one nested <g class="sublayer ..."> a sublayer. Lines in Drawing order
// (edge id, then along the edge). Numbers: fixed notation, at most 3
// decimals, trailing zeros and "-0" dropped, locale-independent.
std::string svg_document(const Drawing& d, const Style& s);
// PNG bytes (8 bit, straight alpha) of the same picture, in the smallest
// colour type that holds every pixel exactly (grey when R = G = B
// everywhere, alpha only when some pixel is not opaque; a black drawing on
// white is 8-bit grey), decoding to the same RGBA either way: area coverage
// by 4x4 supersampling (16 samples a pixel, at ((i+0.5)/4, (j+0.5)/4)),
// round caps and joins, the dash pattern running on along each polyline.
std::vector<uint8_t> png_image(const Drawing& d, const Style& s);
// JSON of conv. §6.
std::string json_document(const Drawing& d);

// Writes bytes to path through a temporary file in the same directory and
// a rename, so that a failure leaves nothing behind and nothing clobbered.
void write_file_atomic(const std::string& path, std::string_view bytes);

// ======================================== plotter-ready drawings --
//
// What `linework render --plot` does to the lines before they are written
// (plot.cpp). Layer by layer (a layer is one visibility and one kind, as
// the --plot SVG groups them; hidden layers first, then visible, kinds in
// EdgeKind order):
//   chain     polylines whose ends meet (within 1e-3 px) are joined into
//             strokes: each connected group of lines becomes the fewest
//             strokes that draw every line once (an Euler walk; a group
//             with 2k odd-degree ends needs max(1, k) strokes), so a closed
//             outline is one stroke;
//   simplify  Douglas-Peucker on every stroke with tolerance `simplify_px`
//             (a stroke's ends are kept);
//   order     strokes reordered and reversed to shorten the pen-up travel
//             from the pen's start at the image origin (0, 0): greedy
//             nearest end first, then 2-opt (a run of strokes reversed
//             whenever that shortens the travel) until no move helps.
// The ink is unchanged except by `simplify`: the same segments, drawn
// once each. Deterministic: no hashing order, no threads.

struct PlotOptions {
    bool chain = true;
    enum class Order : uint8_t { none, greedy, two_opt } order = Order::two_opt;
    double simplify_px = 0.0;  // >= 0; 0: keep every point
};
struct PlotStats {
    size_t lines = 0, strokes = 0;        // polylines before, strokes after
    size_t points_before = 0, points_after = 0;
    // Pen-up travel in pixels, summed over the layers, each layer starting
    // at (0, 0): the lines as rendered (edge order), after the greedy
    // order, and after 2-opt (the final order).
    double travel_before = 0, travel_greedy = 0, travel_after = 0;
};
// Rewrites d.lines as strokes, layer after layer. A stroke's `edge` is the
// edge id of its first line. Throws nothing.
PlotStats plot_lines(Drawing& d, const PlotOptions& opt);

// ================================================ teaching overlays --
//
// What `linework render --annotate` draws over a drawing to show the notes
// at work (annotate.cpp). Each layer is one SVG group <g id="annotate-NAME">
// on top of the visible lines, in the order given, and the same marks in
// the PNG (labels use a seven-segment stroke font, not SVG text, so both
// show the same). Coordinates are image pixels.
//   vertices  a dot at each vertex in front of the near plane, and its index (problem 2)
//   axes      the image rectangle, O (the image centre) and the paper axes e1, e2 (problem 1)
//   splits    a tick across a drawn edge wherever it is cut (problem 3, and pierce points)
//   rays      the midpoint of every piece tested by a ray: green visible, red hidden (problem 4)
//   edges     each drawn edge's id: the "edge" key of --json, EDGE_ID of `linework explain edge`
// A layer exists from the stage that makes it: edges from 2, splits from 3,
// rays at 4 (RenderOptions::stage); before that it is left out.

// Marks of one colour drawn as one union (overlaps do not darken).
struct OverlayGroup {
    Color color;
    double width_px = 1.0;                  // stroke width of the polylines
    double dot_px = 0.0;                    // diameter of the dots
    std::vector<std::vector<dvec2>> lines;  // polylines, round caps and joins
    std::vector<dvec2> dots;                // filled discs
};
struct OverlayLayer {
    std::string name;                  // <g id="annotate-NAME">
    std::vector<OverlayGroup> groups;  // drawn in order
};
struct AnnotateLayers {
    bool vertices = false, axes = false, splits = false, rays = false, edges = false;
};
// "all", or a comma-separated list of vertices, axes, splits, rays, edges. Throws lw::Error.
AnnotateLayers parse_annotate_layers(std::string_view list);
// The layers for the drawing render(scene, cam, opt) makes; splits and
// rays run stages 3-6 again to see the cuts and rays render() discards.
std::vector<OverlayLayer> annotate(const Scene& scene, const Camera& cam, const RenderOptions& opt,
                                   const AnnotateLayers& which);
// One layer as SVG markup.
std::string overlay_svg(const OverlayLayer& layer);
// svg_document and png_image with the overlay layers drawn last, on top.
// `threads` deflate the PNG's pieces side by side (0: all cores); the bytes
// are the same for every count.
std::string svg_document(const Drawing& d, const Style& s, const std::vector<OverlayLayer>& overlays);
std::vector<uint8_t> png_image(const Drawing& d, const Style& s, const std::vector<OverlayLayer>& overlays,
                               int threads = 1);

// ===================================================== comparing drawings --
//
// What `linework diff` does, for golden tests in C++ without a process.
// Every function here throws lw::Error (one line naming the file) on input
// it cannot read; a difference is never an error, it is in the result.
// Results are plain values. Deterministic: no threads, no hashing order.

// Decodes PNG bytes (any colour type and depth; 16-bit is reduced to 8,
// grey and palette expanded to RGBA). `name` is used in error messages.
Image decode_png(const std::vector<uint8_t>& bytes, const std::string& name = "PNG");
// Reads and decodes a PNG file.
Image read_png(const std::string& path);
// Encodes an image as PNG bytes, the encoder png_image() uses (the
// smallest exact colour type; `threads` as there).
std::vector<uint8_t> encode_png(const Image& img, int threads = 1);

// PNG against PNG, after pixelmatch (mapbox): the distance of two pixels is
// their YIQ colour difference, d = sqrt(|dY2 0.5053 + dI2 0.299 + dQ2
// 0.1957| / 35215) in [0, 1] (0 equal; black against white is 0.966),
// translucent pixels first blended over white. A pixel differs when d >
// threshold, unless it is antialiasing (it has both a darker and a brighter
// neighbour, at most two equal ones, and its darkest or brightest neighbour
// has three or more equal neighbours in both images) or, with tolerance_px
// >= 1, unless each image has a colour within threshold of the other's
// pixel at most tolerance_px pixels away (Euclidean).
struct ImageDiffOptions {
    double threshold = 0.1;     // in [0, 1]; pixelmatch's default
    double tolerance_px = 0.5;  // below 1: pixels compared in place only
    bool include_aa = false;    // true: antialiasing pixels count as differences
};

struct ImageDiff {
    bool size_mismatch = false;  // nothing else is compared then
    int width = 0, height = 0;   // of the expected image
    int actual_width = 0, actual_height = 0;
    size_t different = 0;        // pixels that differ
    size_t antialiased = 0;      // over the threshold but taken as antialiasing
    size_t forgiven = 0;         // over the threshold but matched within tolerance_px
    // Bounding box of the differing pixels, x0 <= x < x1, y0 <= y < y1;
    // all 0 when there are none.
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    // Distance d over the pixels that look different from the background
    // (the expected image's most frequent colour; both blended over white)
    // in one image or the other: mean, 99th percentile and maximum; `ink`
    // is how many such pixels there are.
    size_t ink = 0;
    double mean = 0.0, p99 = 0.0, max = 0.0;
    // The expected image faded to 10% grey over white, differing pixels red,
    // antialiasing pixels yellow, forgiven ones orange. Empty on a size mismatch.
    Image image;
    bool equal() const { return !size_mismatch && different == 0; }
};
ImageDiff diff_images(const Image& expected, const Image& actual, const ImageDiffOptions& opt = {});

// Reads a drawing back: the JSON of conv. 6 (json_document's) or an SVG of
// svg_document's (polylines of <g id="visible"> and <g id="hidden">, class =
// kind; other groups are ignored). Fills camera.width/height and lines
// (kind, visible, points; edge from JSON when present, else the line's
// index). Which format: by the first non-blank character, '{' or '<'.
Drawing read_drawing(const std::string& path);
Drawing parse_drawing(const std::string& text, const std::string& name);

// Drawing against drawing, by geometry, separately for each (kind,
// visibility): each polyline is sampled every 0.5 px (ends included) and
// each sample looks for the nearest segment of the other drawing with the
// same kind and visibility. Lines may be split or merged differently. A line
// of EXPECTED is
//   ok       when every sample has a counterpart within tolerance_px,
//   partial  when more than half have one (it got shorter or longer),
//   moved    when at most half have one, but more than half within
//            moved_factor * tolerance_px,
//   missing  otherwise;
// the lines of ACTUAL are judged the same way against EXPECTED (partial,
// moved, and "extra" for missing).
struct LineDiffOptions {
    double tolerance_px = 0.5;  // > 0
    double moved_factor = 4.0;  // >= 1
};

// One line that is not ok, of either drawing.
struct LineIssue {
    enum class What : uint8_t { missing, extra, moved, partial } what = What::missing;
    bool in_expected = true;     // which drawing it is a line of
    size_t index = 0;            // its index in that drawing's lines
    EdgeKind kind = EdgeKind::wire;
    bool visible = true;
    double length_px = 0.0;
    double unmatched_px = 0.0;   // length of its samples with no counterpart within tolerance
    dvec2 first{0.0};            // its first point
};

// Counts for one (kind, visibility) present in either drawing.
struct LineGroup {
    EdgeKind kind = EdgeKind::wire;
    bool visible = true;
    size_t expected = 0, actual = 0;  // lines
    size_t missing = 0, extra = 0;
    size_t moved = 0, moved_actual = 0;      // moved lines of EXPECTED, of ACTUAL
    size_t partial = 0, partial_actual = 0;
    bool equal() const { return missing + extra + moved + moved_actual + partial + partial_actual == 0; }
};

struct LineDiff {
    bool size_mismatch = false;    // image sizes differ (lines are still compared)
    std::vector<LineGroup> groups; // by kind, visible before hidden
    std::vector<LineIssue> issues; // EXPECTED's lines in order, then ACTUAL's
    // Totals over the groups; moved and partial count max(expected side,
    // actual side) per group, so one shifted line counts once.
    size_t missing = 0, extra = 0, moved = 0, partial = 0;
    bool equal() const { return !size_mismatch && missing + extra + moved + partial == 0; }
};
LineDiff diff_drawings(const Drawing& expected, const Drawing& actual, const LineDiffOptions& opt = {});

}  // namespace lw
