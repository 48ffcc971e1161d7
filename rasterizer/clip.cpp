// Stage 4: clipping (CONVENTIONS.md sections 2 and 3). An edge is cut in
// 3-D at the near plane s = s_min before projection, then its image is cut
// to the image rectangle.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "parallel.hpp"
#include "stages.hpp"

namespace lw {
namespace {

// Liang-Barsky: the parameter range of p->q inside [lo, hi]; false if none.
bool clip_to_rect(dvec2 p, dvec2 q, dvec2 lo, dvec2 hi, double& t0, double& t1) {
    t0 = 0.0;
    t1 = 1.0;
    const dvec2 d = q - p;
    const double num[4] = {p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y};
    const double den[4] = {-d.x, d.x, -d.y, d.y};
    for (int i = 0; i < 4; ++i) {
        if (den[i] == 0.0) {
            if (num[i] < 0.0) return false;  // parallel and outside
            continue;
        }
        const double t = num[i] / den[i];  // den t <= num
        if (den[i] < 0.0) t0 = std::max(t0, t);  // entering
        else t1 = std::min(t1, t);               // leaving
    }
    return t0 <= t1;
}

}  // namespace

bool clip_edge(const Scene& scene, const EdgeSet& edges, const Camera& cam, uint32_t id, double s_min, double pad,
               ClippedEdge& out) {
    const Edge& edge = edges.edges[id];
    return clip_segment(cam, edges.point(scene, edge.a), edges.point(scene, edge.b), id, s_min, pad, out);
}

bool clip_segment(const Camera& cam, dvec3 A, dvec3 B, uint32_t id, double s_min, double pad, ClippedEdge& out) {
    double sA = view_distance(cam.frame, A), sB = view_distance(cam.frame, B);
    // Cut in 3-D at s = s_min: the part behind is not drawn.
    if (sA < s_min && sB < s_min) return false;
    if (sA < s_min) {
        A = A + (B - A) * ((s_min - sA) / (sB - sA));
        sA = s_min;
    } else if (sB < s_min) {
        B = B + (A - B) * ((s_min - sB) / (sA - sB));
        sB = s_min;
    }
    out.edge = id;
    out.A = A;
    out.B = B;
    out.sA = sA;
    out.sB = sB;
    out.pa = to_pixel(cam, A);
    out.pb = to_pixel(cam, B);
    // Cut the image to the (padded) image rectangle.
    return clip_to_rect(out.pa, out.pb, dvec2(-pad), dvec2(cam.width + pad, cam.height + pad), out.tau0, out.tau1);
}

namespace {
// Perspective maps tau on pa->pb to t = tau sA / ((1 - tau) sB + tau sA) on A->B.
double t_of(const Camera& cam, const ClippedEdge& e, double tau) {
    return cam.orthographic ? tau : tau * e.sA / ((1.0 - tau) * e.sB + tau * e.sA);
}
}  // namespace

dvec3 point_at(const Camera& cam, const ClippedEdge& e, double tau) { return e.A + (e.B - e.A) * t_of(cam, e, tau); }

double depth_at(const Camera& cam, const ClippedEdge& e, double tau) { return e.sA + (e.sB - e.sA) * t_of(cam, e, tau); }

// Orthographic: a triangle crossing the plane s = 0 hides only with its part
// in front (conv. 5), so its cut by that plane bounds what it hides: an
// outline of its own. (In perspective the cut projects to infinity.)
static void eye_plane_cuts(const Scene& scene, const Camera& cam, std::vector<ClippedEdge>& outlines) {
    for (const Triangle& T : scene.triangles) {
        double s[3];
        for (int k = 0; k < 3; ++k) s[k] = view_distance(cam.frame, scene.positions[T.v[k]]);
        if (!(std::min({s[0], s[1], s[2]}) < 0.0 && std::max({s[0], s[1], s[2]}) > 0.0)) continue;
        dvec3 cut[2];
        int n = 0;
        for (int k = 0; k < 3 && n < 2; ++k) {
            const int j = (k + 1) % 3;
            const dvec3 P = scene.positions[T.v[k]], Q = scene.positions[T.v[j]];
            if (s[k] == 0.0) cut[n++] = P;                                        // a corner on the plane
            else if ((s[k] < 0.0) != (s[j] < 0.0) && s[j] != 0.0) cut[n++] = P + (Q - P) * (s[k] / (s[k] - s[j]));
        }
        ClippedEdge c;
        if (n == 2 && clip_segment(cam, cut[0], cut[1], kNoEdge, -HUGE_VAL, 1.0, c)) outlines.push_back(c);
    }
}

// Stage 4: drawn edges clipped at s = near and to the image; outline edges
// clipped just in front of the eye (occluders are not near-clipped).
void clip_all(const Scene& scene, const Camera& cam, const EdgeSet& edges, double diagonal,
              std::vector<ClippedEdge>& drawn, std::vector<ClippedEdge>& outlines, int threads) {
    const double s_eye = 1e-9 * diagonal;
    // Each chunk of edges writes into its own stretch of the two arrays (its
    // first slot: the drawn / outline edges before it), then the stretches
    // close up in order: the same lists for any thread count, and no array
    // is grown or copied (fresh memory costs more than the clipping here).
    constexpr size_t kChunk = 1 << 14;
    const size_t n = edges.edges.size(), chunks = (n + kChunk - 1) / kChunk;
    std::vector<size_t> first_drawn(chunks + 1, 0), first_outline(chunks + 1, 0), kept_drawn(chunks), kept_outline(chunks);
    for (size_t k = 0; k < chunks; ++k) {
        size_t d = 0, o = 0;
        for (size_t i = k * kChunk; i < std::min(n, (k + 1) * kChunk); ++i) {
            d += edges.edges[i].drawn;
            o += edges.edges[i].outline;
        }
        first_drawn[k + 1] = first_drawn[k] + d;
        first_outline[k + 1] = first_outline[k] + o;
    }
    const size_t drawn0 = drawn.size(), outlines0 = outlines.size();
    drawn.resize(drawn0 + first_drawn[chunks]);
    outlines.resize(outlines0 + first_outline[chunks]);
    parallel_chunks(n, threads, kChunk, [&](int, size_t k, size_t lo, size_t hi) {
        ClippedEdge* d = drawn.data() + drawn0 + first_drawn[k];
        ClippedEdge* o = outlines.data() + outlines0 + first_outline[k];
        size_t nd = 0, no = 0;
        for (uint32_t i = uint32_t(lo); i < hi; ++i) {
            const Edge& e = edges.edges[i];
            ClippedEdge& c = d[nd];
            if (e.drawn && clip_edge(scene, edges, cam, i, cam.near, 0.0, c) && c.pa != c.pb && c.tau1 > c.tau0) ++nd;
            if (e.outline && clip_edge(scene, edges, cam, i, s_eye, 1.0, o[no])) ++no;
        }
        kept_drawn[k] = nd;
        kept_outline[k] = no;
    });
    // Close up the stretches (each moves down, in order, so none overwrites another's unread slots).
    auto close_up = [&](std::vector<ClippedEdge>& v, size_t base, const std::vector<size_t>& first, const std::vector<size_t>& kept) {
        size_t end = base;
        for (size_t k = 0; k < chunks; ++k) {
            const ClippedEdge* from = v.data() + base + first[k];
            if (v.data() + end != from) std::move(from, from + kept[k], v.data() + end);
            end += kept[k];
        }
        v.resize(end);
    };
    close_up(drawn, drawn0, first_drawn, kept_drawn);
    close_up(outlines, outlines0, first_outline, kept_outline);
    if (cam.orthographic) eye_plane_cuts(scene, cam, outlines);
}

}  // namespace lw
