// `linework explain edge`: one drawn edge through stages 4-6 of render():
// where it is cut (problem 3 per crossing outline, problem 4 per pierced
// triangle) and the ray of each piece (problem 4: which triangle hides it).
// The cuts are split_edge's and the verdicts is_hidden's, the renderer's
// own; the causes are found by tracing the same tests edge by edge.
#include <algorithm>
#include <numeric>
#include <cmath>

#include <glm/geometric.hpp>

#include "explain.hpp"

namespace lw::explain {

// render.cpp's stage 4, through the same clip_all.
std::vector<ClippedEdge> drawn_segments(const Scene& scene, const Camera& cam, const EdgeSet& edges) {
    std::vector<ClippedEdge> drawn, outlines;
    clip_all(scene, cam, edges, scene_bounds(scene).diagonal(), drawn, outlines);
    return drawn;
}

std::vector<ClippedEdge> outline_segments(const Scene& scene, const Camera& cam, const EdgeSet& edges) {
    std::vector<ClippedEdge> drawn, outlines;
    clip_all(scene, cam, edges, scene_bounds(scene).diagonal(), drawn, outlines);
    return outlines;
}

namespace {

constexpr double kEnd = 1e-9;  // visibility.cpp: met within a relative 1e-9 of either end does not hide

// split.cpp's tau_of: 3-D parameter t on A->B to 2-D tau on pa->pb.
double tau_of(const Camera& cam, const ClippedEdge& e, double t) {
    return cam.orthographic ? t : t * e.sB / ((1.0 - t) * e.sA + t * e.sB);
}

Val maybe(double x) { return std::isnan(x) ? Val{} : Val::num(x); }

std::string case_name(CrossingTrace::Case c) {
    switch (c) {
        case CrossingTrace::Case::collinear: return "collinear overlap";
        case CrossingTrace::Case::touch_q1: return "touches (Q1 on the line)";
        case CrossingTrace::Case::touch_q2: return "touches (Q2 on the line)";
        case CrossingTrace::Case::crossing: return "crosses";
        default: return "";
    }
}

struct Cause {
    double tau;
    std::string text;
};

// Problem 3 against every outline, with split_edge's filters; appends the causes of kept cuts.
void trace_crossings(Report& r, const Camera& cam, const EdgeSet& edges, const ClippedEdge& e, const Outlines& o,
                     std::vector<Cause>& causes) {
    const dvec2 P1 = e.pa + e.tau0 * (e.pb - e.pa), P2 = e.pa + e.tau1 * (e.pb - e.pa);
    const SegmentFrame frame = segment_frame(P1, P2);
    const dvec2 box_lo = glm::min(P1, P2) - dvec2(1e-9), box_hi = glm::max(P1, P2) + dvec2(1e-9);
    Line& t = r.table("crossings", {"outline", "kind", "case", "α", "β", "τ", "pixel", "s edge", "s outline", "cut"},
                      {"outline", "kind", "case", "alpha", "beta", "tau", "pixel", "s_edge", "s_outline", "cut"});
    for (uint32_t i = 0; i < o.segs.size(); ++i) {
        const ClippedEdge& oe = o.segs[i];
        if (oe.edge == e.edge) continue;
        const dvec2 q_lo = glm::min(o.p[i], o.q[i]), q_hi = glm::max(o.p[i], o.q[i]);
        if (q_hi.x < box_lo.x || q_hi.y < box_lo.y || q_lo.x > box_hi.x || q_lo.y > box_hi.y) continue;
        const CrossingTrace tr = trace_crossing(frame, o.p[i], o.q[i]);  // problem 3
        const dvec2 Q1 = o.p[i], dq = o.q[i] - Q1;
        const double dq2 = glm::dot(dq, dq);
        for (double beta : tr.betas) {
            const double tau_e = e.tau0 + beta * (e.tau1 - e.tau0);
            const dvec2 I = P1 + beta * (P2 - P1);
            const double a = dq2 > 0 ? std::clamp(glm::dot(I - Q1, dq) / dq2, 0.0, 1.0) : 0.0;
            const double s_e = depth_at(cam, e, tau_e), s_o = depth_at(cam, oe, oe.tau0 + a * (oe.tau1 - oe.tau0));
            const bool kept = s_o <= s_e * (1.0 + 1e-7) + 1e-12;  // the outline in front or level: a cut
            const bool real = oe.edge != kNoEdge;
            const std::string name = real ? "edge " + std::to_string(oe.edge) : "cut by s = 0";
            t.rows.push_back({real ? Val::integer(oe.edge) : Val::str("s = 0"),
                              Val::str(real ? kind_name(edges.edges[oe.edge].kind) : "eye plane"),
                              Val::str(case_name(tr.c)), maybe(tr.alpha), Val::num(beta), Val::num(tau_e),
                              Val::vec(I), Val::num(s_e), Val::num(s_o),
                              Val::str(kept ? "yes" : "no: the outline is behind the edge")});
            if (kept) causes.push_back({tau_e, "crossed by " + name + " (problem 3)"});
        }
    }
    if (t.rows.empty()) r.note("No outline edge crosses its image.");
}

// Problem 4 with the edge as the ray (R = A, d = B - A): the triangles it pierces.
void trace_pierces(Report& r, const Scene& scene, const Camera& cam, const EdgeSet& edges, const ClippedEdge& e,
                   const Occluders& occ, std::vector<Cause>& causes) {
    const Edge& edge = edges.edges[e.edge];
    const uint32_t* inc = edges.incident.data() + edge.first_incident;
    Line& t = r.table("pierces", {"triangle", "t on AB", "τ", "(α1, α2, α3)"}, {"triangle", "t", "tau", "alphas"});
    std::vector<uint32_t> by_triangle(occ.item_count());  // (items may be ranked by depth)
    std::iota(by_triangle.begin(), by_triangle.end(), 0u);
    std::sort(by_triangle.begin(), by_triangle.end(), [&](uint32_t a, uint32_t b) { return occ.item(a).tri < occ.item(b).tri; });
    for (const uint32_t k : by_triangle) {
        const OccItem& it = occ.item(k);
        if (std::find(inc, inc + edge.incident_count, it.tri) != inc + edge.incident_count) continue;
        const Triangle& T = scene.triangles[it.tri];
        const RayHit h = ray_triangle_within(e.A, e.B - e.A, it.Q1, scene.positions[T.v[1]], scene.positions[T.v[2]],
                                             it.n, 0.0, 1.0);
        if (!h.hit || !(h.lambda > 0.0 && h.lambda < 1.0)) continue;
        const double tau = tau_of(cam, e, h.lambda);
        if (!(tau > e.tau0 && tau < e.tau1)) continue;
        t.rows.push_back({Val::integer(it.tri), Val::num(h.lambda), Val::num(tau),
                          Val::vec(dvec3(h.alpha1, h.alpha2, h.alpha3))});
        causes.push_back({tau, "pierces triangle " + std::to_string(it.tri) + " (problem 4)"});
    }
    if (t.rows.empty()) r.note("It pierces no triangle.");
}

}  // namespace

Report edge_report(const Scene& scene, const Camera& cam, uint32_t id, const RenderOptions& opt) {
    const EdgeSet edges = render_edges(scene, cam, scene_bounds(scene).diagonal(), opt);  // as render() makes them
    if (id >= edges.edges.size())
        throw Error("edge " + std::to_string(id) + ": the scene has " + std::to_string(edges.edges.size()) +
                    " edges (ids 0.." + std::to_string(edges.edges.size()) + " - 1, the \"edge\" key of --json)");
    const Edge& edge = edges.edges[id];
    const uint32_t* inc = edges.incident.data() + edge.first_incident;
    Report r;
    r.title = "linework explain edge " + std::to_string(id) + ": where it is cut and what hides each piece";
    r.section("edge", "The edge (CONVENTIONS.md section 4)");
    r.value("kind", "kind", "", Val::str(kind_name(edge.kind)));
    const bool crossing = edge.kind == EdgeKind::intersection;
    r.value("a", "a", "", Val::integer(edge.a), crossing ? "vertex id (an end of an intersection line)" : "vertex index");
    r.value("b", "b", "", Val::integer(edge.b), crossing ? "vertex id (an end of an intersection line)" : "vertex index");
    r.value("A", "A", "P of a", Val::vec(edges.point(scene, edge.a)), "world space");
    r.value("B", "B", "P of b", Val::vec(edges.point(scene, edge.b)));
    std::string tris;
    for (uint32_t k = 0; k < edge.incident_count; ++k) tris += (k ? ", " : "") + std::to_string(inc[k]);
    r.value("triangles", "its triangles", "", Val::str(tris.empty() ? "none (a line)" : tris),
            crossing ? "the two that cross here; they never hide it" : "never hide it");
    r.value("drawn", "drawn", "", Val::flag(edge.drawn));
    r.value("outline", "outline", "", Val::flag(edge.outline), "may bound what hides other edges (conv. 5)");
    if (!edge.drawn) {
        r.note("Not drawn: a wire edge, drawn only with --edges all.");
        return r;
    }
    r.section("clip", "Stage 4: clipped at the near plane, then to the image");
    ClippedEdge e;
    const bool in_view = clip_edge(scene, edges, cam, id, cam.near, 0.0, e);
    if (!in_view || e.pa == e.pb || !(e.tau1 > e.tau0)) {
        r.note(!in_view ? "Wholly behind the near plane or outside the image: not drawn."
                        : "Its image is a point or empty: not drawn.");
        return r;
    }
    r.value("A_clipped", "A", "at s ≥ near", Val::vec(e.A));
    r.value("B_clipped", "B", "at s ≥ near", Val::vec(e.B));
    r.value("sA", "sA", "(A − C)·t̂", Val::num(e.sA));
    r.value("sB", "sB", "(B − C)·t̂", Val::num(e.sB));
    r.value("pa", "pa", "pixel of A", Val::vec(e.pa));
    r.value("pb", "pb", "pixel of B", Val::vec(e.pb));
    r.value("tau0", "τ0", "", Val::num(e.tau0), "the part of pa→pb in the image is τ0..τ1");
    r.value("tau1", "τ1", "", Val::num(e.tau1));

    const std::vector<ClippedEdge> drawn = drawn_segments(scene, cam, edges);
    const Outlines outlines = index_outlines(outline_segments(scene, cam, edges), cam, false);
    const Occluders occ = build_occluders(scene, cam, scene_bounds(scene).diagonal(), false, opt.threads, drawn.size());
    SplitScratch scratch;
    scratch.seen_outlines.reset(outlines.segs.size());
    scratch.seen_tris.reset(occ.item_count());
    std::vector<double> taus;
    SplitCounts counts;
    split_edge(scene, cam, edges, e, outlines, occ, scratch, taus, counts);  // the renderer's cuts

    r.section("crossings", "Stage 5a: outline edges crossing its image (problem 3: P = this edge, Q = the outline)");
    std::vector<Cause> causes;
    trace_crossings(r, cam, edges, e, outlines, causes);
    r.section("pierces", "Stage 5b: triangles it pierces (problem 4 with R = A, d = B − A)");
    trace_pierces(r, scene, cam, edges, e, occ, causes);
    r.section("cuts", "Stage 5: the cuts (split_edge, the renderer's own)");
    Line& ct = r.table("cuts", {"τ", "pixel", "why"}, {"tau", "pixel", "why"});
    for (double tau : taus) {
        std::string why = tau == e.tau0 ? "start" : tau == e.tau1 ? "end" : "";
        for (const Cause& c : causes)
            if (c.tau == tau && why.find(c.text) == std::string::npos) why += (why.empty() ? "" : "; ") + c.text;
        if (why.empty()) why = "a face passing in front reaches the touch tolerance (conv. 5)";
        ct.rows.push_back({Val::num(tau), Val::vec(e.pa + tau * (e.pb - e.pa)), Val::str(why)});
    }
    for (const Cause& c : causes)
        if (std::find(taus.begin(), taus.end(), c.tau) == taus.end())
            r.note("τ = " + num_text(c.tau) + ", " + c.text + ", is not among the renderer's cuts!");

    r.section("pieces", "Stage 6: one ray per piece, from its midpoint (problem 4)");
    const Frame& f = cam.frame;
    r.note(cam.orthographic ? "The ray: R = the foot of P on the plane s = 0, d = P − R; it hides P when a triangle meets it\n"
                              "with 1e-9 < λ < 1 − 1e-9, farther than 1e-5 of the scene diagonal from P (conv. 5)."
                            : "The ray: R = C, d = P − C; it hides P when a triangle meets it with 1e-9 < λ < 1 − 1e-9,\n"
                              "farther than 1e-5 of the scene diagonal from P (conv. 5).");
    Line& pt = r.table("pieces", {"piece", "τ from", "τ to", "P (midpoint)", "pixel", "hidden"},
                       {"piece", "tau_from", "tau_to", "P", "pixel", "hidden"});
    Line& ht = r.table("hits", {"piece", "triangle", "λ", "(α1, α2, α3)", "hides"},
                       {"piece", "triangle", "lambda", "alphas", "hides"});
    std::vector<bool> hidden;
    for (size_t i = 0; i + 1 < taus.size(); ++i) {
        const double mid = 0.5 * (taus[i] + taus[i + 1]);
        const dvec3 P = point_at(cam, e, mid);
        const dvec2 px = e.pa + mid * (e.pb - e.pa);
        hidden.push_back(is_hidden(occ, P, px, inc, edge.incident_count));  // the renderer's verdict
        pt.rows.push_back({Val::integer(long(i)), Val::num(taus[i]), Val::num(taus[i + 1]), Val::vec(P), Val::vec(px),
                           Val::flag(hidden.back())});
        const double sP = view_distance(f, P);
        const dvec3 R = cam.orthographic ? P - sP * f.t_hat : f.C, d = P - R;
        std::vector<std::pair<double, std::vector<Val>>> hits;
        bool any = false;
        for (size_t k = 0; k < occ.item_count(); ++k) {
            const OccItem& it = occ.item(uint32_t(k));
            if (it.s_lo >= sP || std::find(inc, inc + edge.incident_count, it.tri) != inc + edge.incident_count) continue;
            const Triangle& T = scene.triangles[it.tri];
            const RayHit h = ray_triangle_within(R, d, it.Q1, scene.positions[T.v[1]], scene.positions[T.v[2]], it.n,
                                                 kEnd, 1.0 - kEnd);
            if (!h.hit) continue;
            const bool hides = (1.0 - h.lambda) * glm::length(d) > occ.near_touch;
            any = any || hides;
            hits.push_back({h.lambda, {Val::integer(long(i)), Val::integer(it.tri), Val::num(h.lambda),
                                       Val::vec(dvec3(h.alpha1, h.alpha2, h.alpha3)),
                                       Val::str(hides ? "yes" : "no: it touches P (within 1e-5 of the diagonal)")}});
        }
        std::sort(hits.begin(), hits.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        for (auto& h : hits) ht.rows.push_back(std::move(h.second));
        if (any != hidden.back()) r.note("piece " + std::to_string(i) + ": the list of hits and is_hidden disagree!");
    }
    if (ht.rows.empty()) r.note("No triangle meets the ray of any piece: every piece is visible.");

    r.section("render", "What render draws for this edge");
    RenderOptions ro = opt;
    ro.keep_hidden = true;
    ro.stage = 4;
    ro.progress = nullptr;
    ro.drop_duplicates = false;  // this edge's own lines, as conv. 4-5 define them
    const Drawing dr = render(scene, cam, ro);
    Line& rt = r.table("polylines", {"visible", "from", "to"}, {"visible", "from", "to"});
    std::vector<std::pair<dvec2, dvec2>> got, want;
    for (const Polyline& p : dr.lines)
        if (p.edge == id) {
            rt.rows.push_back({Val::flag(p.visible), Val::vec(p.points.front()), Val::vec(p.points.back())});
            got.push_back({p.points.front(), p.points.back()});
        }
    // The pieces' verdicts merged into runs as render merges them (runs under 0.001 px dropped).
    for (size_t i = 0, start = 0; i < hidden.size(); ++i)
        if (i + 1 == hidden.size() || hidden[i + 1] != hidden[i]) {
            const dvec2 a = e.pa + taus[start] * (e.pb - e.pa), b = e.pa + taus[i + 1] * (e.pb - e.pa);
            if (glm::length(b - a) >= 1e-3) want.push_back({a, b});
            start = i + 1;
        }
    r.value("matches_render", "the pieces above give this", "", Val::flag(got == want));
    return r;
}

}  // namespace lw::explain
