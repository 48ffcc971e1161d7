// Internal types passed from one stage of render() to the next.
// Each stage is a plain function from one of these to the next; render.cpp
// strings them together.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "intersect.hpp"
#include "linework/linework.hpp"

namespace lw {

// Stage 3 (edges.cpp): one edge of the welded scene.
struct Edge {
    uint32_t a = 0, b = 0;          // vertex ids (EdgeSet::point), a < b for triangle and intersection edges
    EdgeKind kind = EdgeKind::wire;
    bool drawn = false;             // drawn with the current --edges choice
    bool outline = false;           // may change an occluder's coverage (conv. 5)
    uint32_t first_incident = 0;    // its triangles: EdgeSet::incident[first ...
    uint32_t incident_count = 0;    //   ... first + count), never hide it
};

struct EdgeSet {
    std::vector<Edge> edges;           // sorted by (a, b); lines after triangle edges, intersections last
    std::vector<uint32_t> incident;    // triangle indices, grouped per edge
    size_t paired_tjunctions = 0;      // boundary edges paired as in conv. 4
    // Ends of intersection edges, which are no scene vertex: vertex id
    // Scene::positions.size() + i is points[i] (the scene stays const).
    std::vector<dvec3> points;
    // The 3-D point of vertex id v: a scene vertex, else an intersection end.
    dvec3 point(const Scene& scene, uint32_t v) const {
        return v < scene.positions.size() ? scene.positions[v] : points[v - scene.positions.size()];
    }
    // How many edges are drawn.
    size_t drawn_count() const {
        size_t n = 0;
        for (const Edge& e : edges) n += e.drawn;
        return n;
    }
};

// Classifies every edge of the scene as conv. 4 says.
EdgeSet build_edges(const Scene& scene, const Camera& cam, double crease_deg, bool all_edges, int threads = 1);

// Stage 3d (intersection_edges.cpp): the intersection lines (conv. 4, kind
// `intersection`; intersect.hpp) appended to `edges` after every other
// edge, one edge a straight piece, in intersection_segments' order: drawn,
// no outline (a crossing changes no occluder's coverage), incident = the
// two crossing triangles (they never hide their own line). Contact within
// 1e-5 of `diagonal` (conv. 5) is no crossing. Returns the pieces appended.
size_t append_intersection_edges(const Scene& scene, double diagonal, double min_angle_deg, bool within_surface,
                                 int threads, EdgeSet& edges);
// The same in two steps: the pieces alone, with their ends numbered (they
// need only the scene, so they are found while the other edges are built),
// then appended.
struct IntersectionPieces {
    std::vector<IntersectionSeg> segs;
    std::vector<dvec3> ends;        // every distinct end once, in lexicographic order
    std::vector<uint32_t> end_ids;  // segs[i].A is ends[end_ids[2i]], segs[i].B is ends[end_ids[2i + 1]]
};
IntersectionPieces find_intersection_pieces(const Scene& scene, double diagonal, double min_angle_deg,
                                            bool within_surface, int threads);
size_t append_intersection_edges(const Scene& scene, const IntersectionPieces& pieces, EdgeSet& edges);

// Stage 3 as render() runs it: build_edges, then settle_in_face_edges
// (opt.settle_in_face), then append_intersection_edges (opt.intersections).
// `stats`, when given, gets their counts and times. Edge ids (Polyline::edge)
// index the result.
EdgeSet render_edges(const Scene& scene, const Camera& cam, double diagonal, const RenderOptions& opt,
                     RenderStats* stats = nullptr);

// Stage 4 (clip.cpp): an edge clipped in 3-D at s >= s_min and its image,
// clipped to the image rectangle.
struct ClippedEdge {
    uint32_t edge = 0;     // index into EdgeSet::edges
    dvec3 A{0.0}, B{0.0};  // 3-D ends after near clipping
    double sA = 0, sB = 0; // their view distances
    dvec2 pa{0.0}, pb{0.0};// their pixels
    double tau0 = 0, tau1 = 1;  // the part of pa->pb inside the image
};

// Clips `edge` at s >= s_min; false when nothing is in front or in the image.
// `pad` grows the image rectangle (pixels) for the 2-D clip.
bool clip_edge(const Scene& scene, const EdgeSet& edges, const Camera& cam, uint32_t id, double s_min, double pad,
               ClippedEdge& out);

// The same for any segment A-B.
bool clip_segment(const Camera& cam, dvec3 A, dvec3 B, uint32_t id, double s_min, double pad, ClippedEdge& out);
// Edge id of outline segments that are no edge (an occluder's cut by s = 0).
inline constexpr uint32_t kNoEdge = 0xffffffffu;

// Stage 4 for the whole scene: drawn edges clipped at s = near and to the
// image; outline edges clipped just in front of the eye (occluders are not
// near-clipped), plus, orthographic, the occluders' cuts by s = 0.
void clip_all(const Scene& scene, const Camera& cam, const EdgeSet& edges, double diagonal,
              std::vector<ClippedEdge>& drawn, std::vector<ClippedEdge>& outlines, int threads = 1);

// The 3-D point at 2-D parameter tau of pa->pb (perspective is projective:
// tau is not the 3-D parameter).
dvec3 point_at(const Camera& cam, const ClippedEdge& e, double tau);
// The view distance s of that point.
double depth_at(const Camera& cam, const ClippedEdge& e, double tau);

// Stage 5 (split.cpp): problem 3 for two 2-D segments. Appends to `betas` the
// parameters on P1->P2 in [0, 1] where Q1Q2 meets it: one crossing, a
// touching endpoint, or both ends of a collinear overlap.
void segment_crossings(dvec2 P1, dvec2 P2, dvec2 Q1, dvec2 Q2, std::vector<double>& betas);
// The same with problem 3's frame along P1P2 (O = P1, u, v = u-perp, L) made once.
struct SegmentFrame {
    dvec2 O{0.0}, u{1.0, 0.0}, v{0.0, 1.0};
    double L = 0;
};
SegmentFrame segment_frame(dvec2 P1, dvec2 P2);
void segment_crossings(const SegmentFrame& f, dvec2 Q1, dvec2 Q2, std::vector<double>& betas);

// The parameter t in (0, 1) where segment AB pierces triangle Q1Q2Q3, or -1.
double segment_pierce(dvec3 A, dvec3 B, dvec3 Q1, dvec3 Q2, dvec3 Q3);

// Stage 6 (visibility.cpp): problem 4.
struct RayHit {
    bool hit = false;
    double lambda = 0;            // Q = R + lambda d
    double alpha1 = 0, alpha2 = 0, alpha3 = 0;
};
RayHit ray_triangle(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3);
// The normal n = v2 x v3 of problem 4 (not unit unless the sides are perpendicular).
dvec3 triangle_normal(dvec3 Q1, dvec3 Q2, dvec3 Q3);
// Problem 4 with n given, stopping early (hit = false) unless lo < lambda < hi.
RayHit ray_triangle_within(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3, dvec3 n, double lo, double hi);
// Its first step alone: where R + lambda d meets the plane through Q1 with
// normal n; false when the ray is parallel to it. (Inline: the cheap test
// before the whole one; the same arithmetic, so the same lambda.)
inline bool plane_lambda(dvec3 R, dvec3 d, dvec3 Q1, dvec3 n, double& lambda) {
    const double Delta = glm::dot(Q1 - R, n);  // Delta = (Q1 - R).n
    const double delta = glm::dot(d, n);       // delta = d.n
    if (delta == 0.0) return false;            // ray parallel to the plane
    lambda = Delta / delta;
    return true;
}

}  // namespace lw

namespace lw {
// Stage 3b (tjunction.cpp): a boundary edge AB of triangle `tri`.
struct BoundaryEdge {
    uint32_t a, b, tri;
};
// For each edge, the triangle it is paired with (conv. 4), or UINT32_MAX.
std::vector<uint32_t> tjunction_partners(const Scene& scene, const std::vector<BoundaryEdge>& edges, int threads = 1);
}  // namespace lw

#include "fill_later.hpp"
#include "grid.hpp"

namespace lw {

// A float no greater (below) or no less (above) than x: rounding to float
// moves by at most 2^-24 |x|; the margin is 2^-20 |x| plus a hair.
inline float float_below(double x) { return float(x - (std::abs(x) * 0x1p-20 + 1e-30)); }
inline float float_above(double x) { return float(x + (std::abs(x) * 0x1p-20 + 1e-30)); }
// The largest float <= x and the smallest float >= x, for comparing floats
// with x exactly in float arithmetic: for a float f, f <= x exactly when
// f <= float_floor(x), f >= x when f >= float_ceil(x), f < x when
// f < float_ceil(x) (x not NaN).
// (The next float by its bits, inline: std::nextafter is a library call.)
inline float float_step_down(float f) {  // f not NaN, not -inf
    if (f == 0.0f) return -std::numeric_limits<float>::denorm_min();
    const uint32_t b = std::bit_cast<uint32_t>(f);
    return std::bit_cast<float>(f > 0.0f ? b - 1 : b + 1);
}
inline float float_step_up(float f) { return -float_step_down(-f); }
inline float float_floor(double x) {
    const float f = float(x);
    return double(f) > x ? float_step_down(f) : f;
}
inline float float_ceil(double x) {
    const float f = float(x);
    return double(f) < x ? float_step_up(f) : f;
}

// Stage 6 (visibility.cpp): every triangle that may hide something, indexed
// by the image cells its projection covers.
struct OccItem {
    dvec3 Q1{0.0};            // its first vertex
    dvec3 n{0.0};             // n = v2 x v3 (problem 4)
    float s_lo = 0, s_hi = 0; // its range of view distance s, rounded outwards
    uint32_t tri = 0;         // index into Scene::triangles
    float x_lo = -HUGE_VALF, y_lo = -HUGE_VALF, x_hi = HUGE_VALF, y_hi = HUGE_VALF;  // image box, rounded outwards
    // Its image's corners and 1/(side lengths), for a quick filter (items
    // whose corners are all within 1e5 px of the image only).
    float px[3] = {0, 0, 0}, py[3] = {0, 0, 0}, inv_len[3] = {0, 0, 0};
    bool has_image = false;
    bool box_misses(dvec2 lo, dvec2 hi) const { return x_hi < lo.x || y_hi < lo.y || x_lo > hi.x || y_lo > hi.y; }
    // Is pixel p clearly outside its image triangle: more than 0.05 px on
    // the outer side of one side while more than 0.05 px inside another?
    // A quick filter only; the verdict is problem 4's.
    bool image_misses(dvec2 p) const {
        if (!has_image) return false;
        constexpr float kMargin = 0.05f;
        bool below = false, above = false;
        for (int k = 0; k < 3; ++k) {
            const int j = k == 2 ? 0 : k + 1;
            const float dist = ((px[j] - px[k]) * (float(p.y) - py[k]) - (py[j] - py[k]) * (float(p.x) - px[k])) * inv_len[k];
            below |= dist < -kMargin;
            above |= dist > kMargin;
        }
        return below && above;
    }
    // Is pixel p more than 0.05 px inside every side of its image triangle
    // (either winding)? Exact arithmetic on the float corners, which are
    // within 0.01 px of the true ones (|x|, |y| < 1e5).
    bool image_holds(dvec2 p) const {
        if (!has_image) return false;
        constexpr double kMargin = 0.05;
        auto dist = [&](int k) {
            const int j = k == 2 ? 0 : k + 1;
            return ((double(px[j]) - px[k]) * (p.y - py[k]) - (double(py[j]) - py[k]) * (p.x - px[k])) * inv_len[k];
        };
        // The first side's sign is the winding; the others must agree (a side that does not: outside).
        const double d0 = dist(0), sign = d0 > 0 ? 1.0 : -1.0;
        return sign * d0 > kMargin && sign * dist(1) > kMargin && sign * dist(2) > kMargin;
    }
};
// An item's depth range and image box again, a few to a cache line: the
// first, cheap filters of a candidate read only these.
struct OccBox {
    float s_lo = 0, s_hi = 0;
    float x_lo = -HUGE_VALF, y_lo = -HUGE_VALF, x_hi = HUGE_VALF, y_hi = HUGE_VALF;
    bool box_misses(dvec2 lo, dvec2 hi) const { return x_hi < lo.x || y_hi < lo.y || x_lo > hi.x || y_lo > hi.y; }
};
struct Occluders {
    const Scene* scene = nullptr;
    Camera cam;
    double near_touch = 0;          // 1e-5 of the scene diagonal (conv. 5)
    bool brute = false;             // test every triangle
    bool depth_ranked = false;      // items ascend by s_lo (so does every cell list)
    ImageGrid grid;
    CellLists cells;                // indices into `items`
    FilledLater<OccItem> items;     // triangles that project into the image
    std::vector<OccItem> global;    // triangles reaching s <= 0: always tested
    bool has_space = false;         // built only when many edges will ask it (see build_occluders)
    Grid3 space;                    // world-space grid of items then global (index items.size() + g)
    std::vector<OccBox> boxes;      // of item(i) for every i, or none (few queries: not worth the memory)
    const OccItem& item(uint32_t i) const { return i < items.size() ? items[i] : global[i - items.size()]; }
    OccBox box(uint32_t i) const {
        if (!boxes.empty()) return boxes[i];
        const OccItem& it = item(i);
        return {it.s_lo, it.s_hi, it.x_lo, it.y_lo, it.x_hi, it.y_hi};
    }
    size_t item_count() const { return items.size() + global.size(); }
};
// `drawn` is the number of drawn edges that will look for pierce points.
Occluders build_occluders(const Scene& scene, const Camera& cam, double diagonal, bool brute, int threads,
                          size_t drawn = 0);

// Is point P (on a drawn edge, at image pixel `px`) hidden? `incident` are
// the edge's own triangles, which never hide it. Counts one ray.
bool is_hidden(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident);
// The same, trying occluder `hint` (an index as for Occluders::item) first
// and leaving in it the one that hid P: neighbouring points are often hidden
// by the same triangle. The answer never depends on the hint.
inline constexpr uint32_t kNoHint = 0xffffffffu;
bool is_hidden(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident,
               uint32_t& hint);
// Quantitative invisibility of P: how many surfaces meet the segment
// is_hidden tests, with the same tolerances (conv. 5); 0 means visible.
// Each occluding triangle met is a surface, except that triangles sharing a
// vertex met within the contact tolerance of each other (the segment
// through a side or corner they share) count once; coplanar duplicates
// (no shared vertex) count separately. The result is min(count, max_level + 1)
// for max_level >= 0.
int occlusion_level(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident,
                    int max_level);
// Is the whole drawn part P1-P2 of edge e hidden, for certain (cover.cpp)?
// True when faces nearer than the edge by more than the touch tolerance
// cover its image: one face, or faces side by side across shared sides.
// A shortcut before splitting (false says nothing); `incident` as above;
// `triangle_edges` is triangle_edge_count(edges). `hint`: as for is_hidden
// (the face found last time is tried first; the answer never depends on it).
bool hidden_whole(const Occluders& occ, const EdgeSet& edges, size_t triangle_edges, const ClippedEdge& e, dvec2 P1,
                  dvec2 P2, const uint32_t* incident, uint32_t n_incident, uint32_t& hint);
// How many edges come first, sorted by (a, b): the triangle edges.
size_t triangle_edge_count(const EdgeSet& edges);

// Calls f(i) once for every occluder item(i) that may meet the segment A-B
// (image pa-pb): from the world grid when there is one, else the image grid;
// it may leave out items whose s_lo is above `s_max`.
template <class F>
void for_occluders_along(const Occluders& occ, dvec3 A, dvec3 B, dvec2 pa, dvec2 pb, SeenStamps& seen, F&& f,
                         float s_max = HUGE_VALF) {
    const uint32_t n_items = uint32_t(occ.items.size()), n_all = uint32_t(occ.item_count());
    if (occ.brute) {
        for (uint32_t i = n_items; i < n_all; ++i) f(i);
        for (uint32_t i = 0; i < n_items; ++i) f(i);
        return;
    }
    seen.next_query();
    if (occ.has_space) {
        occ.space.for_segment(A, B, [&](size_t c) {
            const uint32_t* end = occ.space.cells.end(c);
            for (const uint32_t* it = occ.space.cells.begin(c); it != end; ++it) {
                // Depth-ranked items come first in a list, nearest first, the global ones after them.
                if (occ.depth_ranked && *it < n_items && occ.box(*it).s_lo > s_max) {
                    it = std::lower_bound(it, end, n_items);
                    if (it == end) break;
                }
                if (seen.first_visit(*it)) f(*it);
            }
        });
        return;
    }
    for (uint32_t i = n_items; i < n_all; ++i) f(i);
    occ.grid.for_segment(pa, pb, [&](size_t c) {
        for (const uint32_t* it = occ.cells.begin(c); it != occ.cells.end(c); ++it)
            if (seen.first_visit(*it)) f(*it);
    });
}

// Stage 5 (split.cpp): outline edges indexed by the image cells they cross.
struct Outlines {
    std::vector<ClippedEdge> segs;
    std::vector<dvec2> p, q;        // each seg's part inside the image
    struct Box {
        dvec2 lo, hi;               // min(p, q), max(p, q)
        uint32_t edge;              // segs[i].edge
    };
    std::vector<Box> box;           // the first filter of a crossing candidate reads only this
    bool brute = false;
    ImageGrid grid;
    CellLists cells;
};
Outlines index_outlines(std::vector<ClippedEdge> segs, const Camera& cam, bool brute, int threads = 1);

// Scratch memory of one worker, reused edge after edge.
struct SplitScratch {
    SeenStamps seen_outlines, seen_tris;
    std::vector<double> betas, taus;
    uint32_t cover_hint = kNoHint;  // hidden_whole's last face
};
struct SplitCounts {
    size_t crossings = 0, crossings_behind = 0, pierces = 0, band_cuts = 0;
    size_t hidden_whole = 0;  // edges wholly under nearer faces: not split
};

// The sorted, distinct parameters tau (on pa->pb) where drawn edge e is cut,
// including its ends tau0 and tau1.
void split_edge(const Scene& scene, const Camera& cam, const EdgeSet& edges, const ClippedEdge& e,
                const Outlines& outlines, const Occluders& occ, SplitScratch& scratch,
                std::vector<double>& taus, SplitCounts& counts);

}  // namespace lw
