// Stage 5: where drawn edges are cut (CONVENTIONS.md section 5): 2-D
// crossings with outline edges (notes, problem 3) and 3-D pierce points.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "stages.hpp"

namespace lw {
namespace {

// |y| below this many pixels counts as on the line P1P2.
constexpr double kOnLine = 1e-9;

int sgn(double y) { return std::abs(y) <= kOnLine ? 0 : (y > 0 ? 1 : -1); }

}  // namespace

SegmentFrame segment_frame(dvec2 P1, dvec2 P2) {
    SegmentFrame f;
    f.L = glm::length(P2 - P1);
    f.O = P1;                                                 // origin O := P1
    f.u = f.L > 0.0 ? (P2 - P1) / f.L : dvec2(1.0, 0.0);      // u = (P2 - P1)/|P2 - P1|
    f.v = {-f.u.y, f.u.x};                                    // v = u-perp
    return f;
}

void segment_crossings(const SegmentFrame& f, dvec2 Q1, dvec2 Q2, std::vector<double>& betas) {
    if (!(f.L > 0.0)) return;
    const double x1 = glm::dot(Q1 - f.O, f.u), y1 = glm::dot(Q1 - f.O, f.v);  // x1, y1
    const double x2 = glm::dot(Q2 - f.O, f.u), y2 = glm::dot(Q2 - f.O, f.v);  // x2, y2
    const int s1 = sgn(y1), s2 = sgn(y2);
    if (s1 == s2 && s1 != 0) return;  // sgn(y1) = sgn(y2): same side, no crossing
    const double L = f.L;
    auto keep = [&](double beta) {
        if (beta >= 0.0 && beta <= 1.0) betas.push_back(beta);
    };
    if (s1 == 0 && s2 == 0) {  // collinear: both ends of the overlap
        const double lo = std::max(0.0, std::min(x1, x2)), hi = std::min(L, std::max(x1, x2));
        if (lo <= hi) {
            keep(lo / L);
            keep(hi / L);
        }
        return;
    }
    if (s1 == 0) return keep(x1 / L);  // Q1 touches P1P2's line
    if (s2 == 0) return keep(x2 / L);  // Q2 touches it
    const double alpha = y1 / (y1 - y2);                     // alpha = y1/(y1 - y2)
    const dvec2 I = (1.0 - alpha) * Q1 + alpha * Q2;         // I = (1 - alpha)Q1 + alpha Q2
    keep(glm::dot(I - f.O, f.u) / L);                        // beta = |I - P1|/|P2 - P1| (signed)
}

void segment_crossings(dvec2 P1, dvec2 P2, dvec2 Q1, dvec2 Q2, std::vector<double>& betas) {
    segment_crossings(segment_frame(P1, P2), Q1, Q2, betas);
}

double segment_pierce(dvec3 A, dvec3 B, dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    // R = A, d = B - A (problem 4), met strictly between A and B.
    const RayHit h = ray_triangle_within(A, B - A, Q1, Q2, Q3, triangle_normal(Q1, Q2, Q3), 0.0, 1.0);
    return h.hit ? h.lambda : -1.0;
}

}  // namespace lw

namespace lw {
namespace {

// 3-D parameter t on A->B to 2-D tau on pa->pb: tau = t sB / ((1 - t) sA + t sB).
double tau_of(const Camera& cam, const ClippedEdge& e, double t) {
    return cam.orthographic ? t : t * e.sB / ((1.0 - t) * e.sA + t * e.sB);
}

// How far in front of P, along P's ray (conv. 5), the plane of the occluder
// lies: (1 - lambda)|d|, negative when the plane is behind P. Made once per
// occluder: what does not depend on P (perspective: R = C and (Q1 - R).n).
struct GapInFront {
    const Camera& cam;
    const OccItem& it;
    double Delta_C = glm::dot(it.Q1 - cam.frame.C, it.n);  // Delta = (Q1 - R).n for R = C
    double operator()(dvec3 P) const {
        const Frame& f = cam.frame;
        const dvec3 R = cam.orthographic ? P - view_distance(f, P) * f.t_hat : f.C;
        const dvec3 d = P - R;
        const double Delta = cam.orthographic ? glm::dot(it.Q1 - R, it.n) : Delta_C;
        const double lambda = Delta / glm::dot(d, it.n);
        return (1.0 - lambda) * glm::length(d);
    }
    // The same gap is h k: h = (P - Q1).n, P's height over the plane (times
    // |n|), and k = |d|/(d.n), which hardly changes near the plane.
    double k(dvec3 P) const {
        const Frame& f = cam.frame;
        const dvec3 d = cam.orthographic ? view_distance(f, P) * f.t_hat : P - f.C;
        return glm::length(d) / glm::dot(d, it.n);
    }
};

// Where gap(t) reaches tol between t_c (gap 0) and t_end (gap >= tol),
// by bisection (at most 60 halvings): the last t tested with gap >= tol.
template <class Gap>
double bisect_band_end(double t_c, double t_end, double tol, Gap&& gap) {
    double lo = t_c, hi = t_end;  // gap - tol < 0 at lo, >= 0 at hi
    bool lo_tested = false;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        // Once mid repeats an end already tested, every later step repeats it too.
        if (mid == hi || (mid == lo && lo_tested)) break;
        if (gap(mid) >= tol) {
            hi = mid;
        } else {
            lo = mid;
            lo_tested = true;
        }
    }
    return hi;
}

// conv. 5: a face met within near_touch of P does not hide P, so past the
// point t_c where the edge crosses the occluder's plane P stays visible until
// the face is near_touch in front of it. At a grazing angle that is far from
// t_c: cut the edge there too. Only the slab within near_touch of the plane
// can hold that point, and only if the occluder is there in the image.
void touch_band_splits(const Camera& cam, const ClippedEdge& e, const OccItem& it, dvec3 Q2, dvec3 Q3, double tol,
                       double t_c, std::vector<double>& taus, SplitCounts& counts) {
    const double h0 = glm::dot(e.A - it.Q1, it.n), h1 = glm::dot(e.B - it.Q1, it.n);
    const double w = tol * glm::length(it.n) / std::abs(h1 - h0);  // the slab's half width in t
    const double t_lo = std::max(0.0, t_c - w), t_hi = std::min(1.0, t_c + w);
    // The barycentric coordinates of the ray's hit at the slab's two ends (each made once, when first asked).
    auto hit_at = [&](double t) {
        const dvec3 P = e.A + (e.B - e.A) * t;
        const Frame& f = cam.frame;
        const dvec3 R = cam.orthographic ? P - view_distance(f, P) * f.t_hat : f.C;
        return ray_triangle_within(R, P - R, it.Q1, Q2, Q3, it.n, -HUGE_VAL, HUGE_VAL);
    };
    const RayHit r_lo = hit_at(t_lo);
    RayHit r_hi;
    bool have_hi = false;
    auto outside = [](const RayHit& r, int k) { return (k == 0 ? r.alpha1 : k == 1 ? r.alpha2 : r.alpha3) < -1e-9; };
    for (int k = 0; k < 3; ++k) {  // the ray's hit runs along a line in the plane: outside at both ends is outside
        if (!outside(r_lo, k)) continue;
        if (!have_hi) r_hi = hit_at(t_hi), have_hi = true;
        if (outside(r_hi, k)) return;
    }
    const GapInFront gap_in_front{cam, it};
    for (double t_end : {t_lo, t_hi}) {
        if (!(gap_in_front(e.A + (e.B - e.A) * t_end) >= tol)) continue;  // no band edge on this side
        // h is linear, h0 + t (h1 - h0): solve h k = tol for t with k taken at
        // the last t; a few steps settle it (orthographic, k is constant: the
        // second step only confirms the first).
        double t = t_end;
        bool settled = false;
        for (int i = 0; i < 8 && !settled; ++i) {
            const double next = (tol / gap_in_front.k(e.A + (e.B - e.A) * t) - h0) / (h1 - h0);
            if (!(std::min(t_c, t_end) <= next && next <= std::max(t_c, t_end))) break;  // (not finite, or off the slab)
            settled = next == t;
            t = next;
        }
        if (!settled) t = bisect_band_end(t_c, t_end, tol, [&](double u) { return gap_in_front(e.A + (e.B - e.A) * u); });
        const double tau = tau_of(cam, e, t);
        if (tau > e.tau0 && tau < e.tau1) {
            taus.push_back(tau);
            ++counts.band_cuts;
        }
    }
}

}  // namespace

Outlines index_outlines(std::vector<ClippedEdge> segs, const Camera& cam, bool brute, int threads) {
    Outlines o;
    o.segs = std::move(segs);
    o.brute = brute;
    double length = 0;
    o.p.reserve(o.segs.size());
    o.q.reserve(o.segs.size());
    o.box.reserve(o.segs.size());
    for (const ClippedEdge& s : o.segs) {
        o.p.push_back(s.pa + s.tau0 * (s.pb - s.pa));
        o.q.push_back(s.pa + s.tau1 * (s.pb - s.pa));
        length += glm::length(o.q.back() - o.p.back());
        o.box.push_back({glm::min(o.p.back(), o.q.back()), glm::max(o.p.back(), o.q.back()), s.edge});
    }
    if (brute) return o;
    // Cells about half the mean outline length, within [3, 64] pixels: a
    // drawn edge then meets few outlines that only share its cells.
    const double mean = o.segs.empty() ? 64.0 : length / double(o.segs.size());
    o.grid = ImageGrid(cam.width, cam.height, std::clamp(mean * 0.5, 3.0, 64.0));
    o.cells.build(o.grid.cells(), o.segs.size(), [&](size_t i, auto emit) { o.grid.for_segment(o.p[i], o.q[i], emit); }, threads);
    return o;
}

void split_edge(const Scene& scene, const Camera& cam, const EdgeSet& edges, const ClippedEdge& e,
                const Outlines& outlines, const Occluders& occ, SplitScratch& scratch,
                std::vector<double>& taus, SplitCounts& counts) {
    const dvec2 P1 = e.pa + e.tau0 * (e.pb - e.pa), P2 = e.pa + e.tau1 * (e.pb - e.pa);
    const double span = e.tau1 - e.tau0;
    taus.clear();
    taus.push_back(e.tau0);
    taus.push_back(e.tau1);
    // Crossings with the outlines near it (problem 3).
    std::vector<double>& betas = scratch.betas;
    betas.clear();
    const SegmentFrame frame = segment_frame(P1, P2);  // problem 3's frame along P1P2
    const dvec2 box_lo = glm::min(P1, P2) - dvec2(1e-9), box_hi = glm::max(P1, P2) + dvec2(1e-9);
    // A crossing where the outline lies behind the edge cannot change what
    // hides the edge (the occluders it bounds start or end beyond the
    // point): only crossings with the outline in front, or level, are kept.
    auto cross = [&](uint32_t i) {
        const Outlines::Box& ob = outlines.box[i];
        if (ob.edge == e.edge) return;
        if (ob.hi.x < box_lo.x || ob.hi.y < box_lo.y || ob.lo.x > box_hi.x || ob.lo.y > box_hi.y) return;  // boxes apart
        const ClippedEdge& o = outlines.segs[i];
        const size_t first = betas.size();
        segment_crossings(frame, outlines.p[i], outlines.q[i], betas);
        size_t kept = first;
        const dvec2 Q1 = outlines.p[i], dq = outlines.q[i] - Q1;
        const double dq2 = glm::dot(dq, dq);
        for (size_t k = first; k < betas.size(); ++k) {
            const double tau_e = e.tau0 + betas[k] * span;
            const dvec2 I = P1 + betas[k] * (P2 - P1);
            const double a = dq2 > 0 ? std::clamp(glm::dot(I - Q1, dq) / dq2, 0.0, 1.0) : 0.0;
            const double tau_o = o.tau0 + a * (o.tau1 - o.tau0);
            const double s_e = depth_at(cam, e, tau_e), s_o = depth_at(cam, o, tau_o);
            if (s_o <= s_e * (1.0 + 1e-7) + 1e-12) betas[kept++] = betas[k];
        }
        counts.crossings_behind += betas.size() - kept;
        betas.resize(kept);
    };
    if (outlines.brute) {
        for (uint32_t i = 0; i < outlines.segs.size(); ++i) cross(i);
    } else {
        scratch.seen_outlines.next_query();
        outlines.grid.for_segment(P1, P2, [&](size_t c) {
            for (const uint32_t* it = outlines.cells.begin(c); it != outlines.cells.end(c); ++it)
                if (scratch.seen_outlines.first_visit(*it)) cross(*it);
        });
    }
    counts.crossings += betas.size();
    for (double b : betas) taus.push_back(e.tau0 + b * span);
    // Points where the edge pierces a triangle in 3-D.
    const Edge& edge = edges.edges[e.edge];
    const uint32_t* inc = edges.incident.data() + edge.first_incident;
    // Depth range of the edge, widened by the touch tolerance (see touch_band_splits).
    const float s_lo = float_below(std::min(e.sA, e.sB) - occ.near_touch);
    const float s_hi = float_above(std::max(e.sA, e.sB) + occ.near_touch);
    for_occluders_along(occ, e.A, e.B, P1, P2, scratch.seen_tris, [&](uint32_t i) {
        const OccBox b = occ.box(i);
        if (b.s_hi < s_lo || b.s_lo > s_hi) return;  // no common depth: cannot meet
        if (b.box_misses(box_lo, box_hi)) return;      // no common image box: cannot meet
        const OccItem& it = occ.item(i);
        if (std::find(inc, inc + edge.incident_count, it.tri) != inc + edge.incident_count) return;
        double lam = 0.0;
        if (!plane_lambda(e.A, e.B - e.A, it.Q1, it.n, lam) || !(lam > 0.0 && lam < 1.0)) return;  // the edge does not cross T's plane
        const Triangle& T = scene.triangles[it.tri];
        const RayHit h = ray_triangle_within(e.A, e.B - e.A, it.Q1, scene.positions[T.v[1]],
                                             scene.positions[T.v[2]], it.n, 0.0, 1.0);
        if (h.hit) {
            const double tau = tau_of(cam, e, lam);
            if (tau > e.tau0 && tau < e.tau1) {
                taus.push_back(tau);
                ++counts.pierces;
            }
        }
        touch_band_splits(cam, e, it, scene.positions[T.v[1]], scene.positions[T.v[2]], occ.near_touch, lam, taus,
                          counts);
    }, s_hi);
    std::sort(taus.begin(), taus.end());
    taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
}

}  // namespace lw
