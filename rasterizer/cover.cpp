// A shortcut before stage 5 (CONVENTIONS.md section 5): a drawn edge whose
// whole image lies under faces that are all nearer than it by more than the
// touch tolerance is hidden at every point, whatever cuts it. Such an edge is
// one hidden piece, with no crossing, pierce or ray. False says nothing.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "stages.hpp"

namespace lw {
namespace {

constexpr double kMargin = 0.05;  // pixels inside a face's image that count as surely inside
constexpr int kMaxSteps = 12;     // faces crossed along one edge at most
constexpr int kMaxStarts = 2;     // faces under P1 a walk starts from

// What the walk asks of the scene, and the limits a covering face must meet.
struct Walk {
    const Scene& scene;
    const Camera& cam;
    const EdgeSet& edges;
    size_t triangle_edges;
    const uint32_t* incident;
    uint32_t n_incident;
    double s_front, s_floor;  // every vertex's s in (s_floor, s_front)
};

// A face's image: its pixels and vertex ids, and sign making its inside positive.
struct FaceImage {
    uint32_t tri = 0;
    uint32_t v[3] = {0, 0, 0};
    dvec2 p[3];
    double orient = 1.0;
    // Signed distance (px) of x from side k (p[k] -> p[k+1]), inside positive.
    double side(int k, dvec2 x) const {
        const dvec2 a = p[k], b = p[k == 2 ? 0 : k + 1], d = b - a;
        return orient * (d.x * (x.y - a.y) - d.y * (x.x - a.x)) / std::sqrt(d.x * d.x + d.y * d.y);
    }
};

// The image of triangle t if it may cover: not the edge's own, wholly
// within the depth limits, and not degenerate in the image.
bool front_face(const Walk& w, uint32_t t, FaceImage& f) {
    if (std::find(w.incident, w.incident + w.n_incident, t) != w.incident + w.n_incident) return false;
    const Triangle& T = w.scene.triangles[t];
    f.tri = t;
    for (int k = 0; k < 3; ++k) {
        const dvec3 P = w.scene.positions[T.v[k]];
        const double s = view_distance(w.cam.frame, P);
        if (!(s < w.s_front && s > w.s_floor)) return false;
        f.v[k] = T.v[k];
        f.p[k] = to_pixel(w.cam, P);
    }
    const dvec2 e1 = f.p[1] - f.p[0], e2 = f.p[2] - f.p[0];
    const double area2 = e1.x * e2.y - e1.y * e2.x;
    if (!(std::abs(area2) > 1e-6)) return false;
    f.orient = area2 > 0 ? 1.0 : -1.0;
    return true;
}

// The face across side k of f (sharing both its vertices), if it may cover.
bool across(const Walk& w, const FaceImage& f, int k, FaceImage& g) {
    const uint32_t a = std::min(f.v[k], f.v[k == 2 ? 0 : k + 1]), b = std::max(f.v[k], f.v[k == 2 ? 0 : k + 1]);
    const auto first = w.edges.edges.begin(), last = first + ptrdiff_t(w.triangle_edges);
    const auto it = std::lower_bound(first, last, std::pair(a, b), [](const Edge& e, std::pair<uint32_t, uint32_t> key) {
        return e.a != key.first ? e.a < key.first : e.b < key.second;
    });
    if (it == last || it->a != a || it->b != b || it->incident_count != 2) return false;
    const uint32_t* inc = w.edges.incident.data() + it->first_incident;
    const uint32_t t = inc[0] == f.tri ? inc[1] : inc[0];
    if (t == f.tri || !front_face(w, t, g)) return false;
    const Triangle& T = w.scene.triangles[t];
    const bool shares = std::count(T.v, T.v + 3, a) == 1 && std::count(T.v, T.v + 3, b) == 1;
    return shares;
}

// Does a chain of faces, from f (whose image holds P1 kMargin inside), cover
// P1-P2? Inside each face the segment stays kMargin from every side but the
// ones it enters and leaves by, and it leaves only through a side shared
// with the next face, whose image lies beyond that side (no fold), kMargin
// away from the side's ends. Every point is then inside a face's image, or
// on a side two faces share, which the ray test counts as met (problem 4's
// tolerance on a shared side).
bool walk_covers(const Walk& w, FaceImage f, dvec2 P1, dvec2 P2) {
    int entry = -1;
    double t_in = 0.0;
    for (int step = 0; step < kMaxSteps; ++step) {
        // Where the segment leaves f (none: P2 is inside it).
        double d1[3], d2[3], t_out = 1.0;
        int exit = -1;
        for (int k = 0; k < 3; ++k) {
            d1[k] = f.side(k, P1), d2[k] = f.side(k, P2);
            if (k == entry || !(d2[k] < 0.0)) continue;
            const double t = d1[k] / (d1[k] - d2[k]);
            if (t < t_out) t_out = t, exit = k;
        }
        // The other sides stay kMargin away at both ends, so all along (distance is linear).
        for (int k = 0; k < 3; ++k) {
            if (k == entry || k == exit) continue;
            if (!(d1[k] + t_in * (d2[k] - d1[k]) >= kMargin && d1[k] + t_out * (d2[k] - d1[k]) >= kMargin)) return false;
        }
        if (exit < 0) return true;
        if (!(t_out >= t_in)) return false;  // (rounding at a sliver's corner: no way on)
        // Through the middle of a shared side into a face beyond it.
        const dvec2 X = P1 + t_out * (P2 - P1);
        const int k2 = exit == 2 ? 0 : exit + 1;
        if (!(glm::length(X - f.p[exit]) >= kMargin && glm::length(X - f.p[k2]) >= kMargin)) return false;
        FaceImage g;
        if (!across(w, f, exit, g)) return false;
        int g_entry = -1, g_third = -1;
        for (int k = 0; k < 3; ++k) {
            const uint32_t u = g.v[k], v = g.v[k == 2 ? 0 : k + 1];
            if ((u == f.v[exit] && v == f.v[k2]) || (u == f.v[k2] && v == f.v[exit])) g_entry = k;
            if (g.v[k] != f.v[exit] && g.v[k] != f.v[k2]) g_third = k;
        }
        if (g_entry < 0 || g_third < 0 || !(f.side(exit, g.p[g_third]) <= -kMargin)) return false;  // folded over
        f = g;
        entry = g_entry;
        t_in = t_out;
    }
    return false;
}

}  // namespace

size_t triangle_edge_count(const EdgeSet& edges) {
    size_t n = 0;
    while (n < edges.edges.size() && edges.edges[n].kind != EdgeKind::line && edges.edges[n].kind != EdgeKind::intersection) ++n;
    return n;
}

bool hidden_whole(const Occluders& occ, const EdgeSet& edges, size_t triangle_edges, const ClippedEdge& e, dvec2 P1,
                  dvec2 P2, const uint32_t* incident, uint32_t n_incident, uint32_t& hint) {
    if (occ.brute || !occ.depth_ranked) return false;
    const double s_min = std::min(e.sA, e.sB), s_max = std::max(e.sA, e.sB);
    // Nearer than every point of the edge by more than the tolerance (and by
    // a part of its depth, so that the hit is not at either end of the ray).
    const double s_front = std::min(s_min - 2.0 * occ.near_touch, s_min - 1e-6 * s_max);
    if (!(s_front > 0.0)) return false;
    const dvec2 lo = glm::min(P1, P2), hi = glm::max(P1, P2);
    // P1's cell lists every face whose image holds P1, if P1 is on the grid
    // (cell_of clamps): only then is the answer the same with or without the
    // hint, the face that covered the last edge.
    const bool on_grid = P1.x >= 0 && P1.y >= 0 && P1.x < occ.grid.nx * occ.grid.cell && P1.y < occ.grid.ny * occ.grid.cell;
    if (!on_grid) return false;
    // The boxes are compared in float arithmetic, exactly (float_floor/ceil):
    // b < s_front, b.lo <= x and b.hi >= x as the doubles would have it.
    const float front = float_ceil(s_front);
    const float p1_lo[2] = {float_floor(P1.x), float_floor(P1.y)}, p1_hi[2] = {float_ceil(P1.x), float_ceil(P1.y)};
    const float seg_lo[2] = {float_floor(lo.x), float_floor(lo.y)}, seg_hi[2] = {float_ceil(hi.x), float_ceil(hi.y)};
    auto box_holds = [&](const OccBox& b, const float* need_lo, const float* need_hi) {
        return (b.x_lo <= need_lo[0]) & (b.y_lo <= need_lo[1]) & (b.x_hi >= need_hi[0]) & (b.y_hi >= need_hi[1]);
    };
    // A face wholly nearer than s_front whose image holds P1, its box b
    // holding need_lo-need_hi (the segment's box: one whose image holds P2
    // too covers the segment).
    auto holds_p1 = [&](uint32_t i, const OccBox& b, const float* need_lo, const float* need_hi) {
        if (!((b.s_hi < front) & box_holds(b, need_lo, need_hi))) return false;
        const OccItem& item = occ.item(i);
        if (!item.has_image || !(double(item.s_lo) > 1e-6 * s_max)) return false;
        if (std::find(incident, incident + n_incident, item.tri) != incident + n_incident) return false;
        return item.image_holds(P1);
    };
    if (hint < occ.items.size() && holds_p1(hint, occ.box(hint), seg_lo, seg_hi) && occ.item(hint).image_holds(P2))
        return true;
    // One pass over P1's cell, nearest first: a face holding the segment
    // covers it; the first faces holding P1 start walks if none does.
    const size_t c = occ.grid.cell_of(P1);
    uint32_t starts[kMaxStarts], n_starts = 0;
    for (const uint32_t* it = occ.cells.begin(c); it != occ.cells.end(c); ++it) {
        const OccBox b = occ.box(*it);
        if (!(b.s_lo < front)) break;  // nearest first: the rest start behind the limit
        const bool start = n_starts < kMaxStarts;  // (past the walks' starts, only a face holding the segment helps)
        if (!holds_p1(*it, b, start ? p1_lo : seg_lo, start ? p1_hi : seg_hi)) continue;
        if (box_holds(b, seg_lo, seg_hi) && occ.item(*it).image_holds(P2)) {
            hint = *it;
            return true;
        }
        if (start) starts[n_starts++] = occ.item(*it).tri;
    }
    // Faces side by side under it: a walk across their shared sides.
    const Walk w{*occ.scene, occ.cam, edges, triangle_edges, incident, n_incident, s_front, 1e-6 * s_max};
    for (uint32_t k = 0; k < n_starts; ++k) {
        FaceImage f;
        if (front_face(w, starts[k], f) && f.side(0, P1) >= kMargin && f.side(1, P1) >= kMargin && f.side(2, P1) >= kMargin &&
            walk_covers(w, f, P1, P2))
            return true;
    }
    return false;
}

}  // namespace lw
