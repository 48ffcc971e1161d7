// The whole pipeline for one camera: the stages in order, each a plain
// function from one data type to the next.
#include <chrono>

#include <glm/geometric.hpp>

#include "stages.hpp"

namespace lw {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Stage 4: drawn edges clipped at s = near and to the image; outline edges
// clipped just in front of the eye (occluders are not near-clipped).
void clip_all(const Scene& scene, const Camera& cam, const EdgeSet& edges, double diagonal,
              std::vector<ClippedEdge>& drawn, std::vector<ClippedEdge>& outlines) {
    const double s_eye = 1e-9 * diagonal;
    for (uint32_t i = 0; i < edges.edges.size(); ++i) {
        const Edge& e = edges.edges[i];
        ClippedEdge c;
        if (e.drawn && clip_edge(scene, cam, e, i, cam.near, 0.0, c) && c.pa != c.pb && c.tau1 > c.tau0)
            drawn.push_back(c);
        if (e.outline && clip_edge(scene, cam, e, i, s_eye, 1.0, c)) outlines.push_back(c);
    }
}

// Stage 6 and 7 for one edge: a ray per piece, then neighbouring pieces of
// equal visibility merged into one polyline.
void visible_runs(const EdgeSet& edges, const Camera& cam, const ClippedEdge& e, const Occluders& occ,
                  const std::vector<double>& taus, bool keep_hidden, std::vector<Polyline>& out,
                  RenderStats& stats) {
    const Edge& edge = edges.edges[e.edge];
    const uint32_t* inc = edges.incident.data() + edge.first_incident;
    auto pixel = [&](double tau) { return e.pa + tau * (e.pb - e.pa); };
    size_t run_start = 0;
    bool run_visible = true;
    for (size_t i = 0; i + 1 < taus.size(); ++i) {
        const double mid = 0.5 * (taus[i] + taus[i + 1]);  // the piece's midpoint
        const bool visible = !is_hidden(occ, point_at(cam, e, mid), pixel(mid), inc, edge.incident_count);
        ++stats.rays;
        ++stats.pieces;
        if (i == 0) run_visible = visible;
        if (visible != run_visible) {
            if (run_visible || keep_hidden)
                out.push_back({{pixel(taus[run_start]), pixel(taus[i])}, run_visible, edge.kind, e.edge});
            run_start = i;
            run_visible = visible;
        }
    }
    if (run_visible || keep_hidden)
        out.push_back({{pixel(taus[run_start]), pixel(taus.back())}, run_visible, edge.kind, e.edge});
}

}  // namespace

Drawing render(const Scene& scene, const Camera& cam, const RenderOptions& opt) {
    Drawing d;
    d.camera = cam;
    RenderStats& st = d.stats;
    const double diagonal = scene_bounds(scene).diagonal();
    st.triangles = scene.triangles.size();
    st.vertices = scene.positions.size();

    auto t0 = Clock::now();
    const EdgeSet edges = build_edges(scene, cam, opt.crease_deg, opt.all_edges);  // stage 3
    st.seconds_edges = since(t0);

    t0 = Clock::now();
    std::vector<ClippedEdge> drawn, outline_segs;
    clip_all(scene, cam, edges, diagonal, drawn, outline_segs);  // stage 4
    const Outlines outlines = index_outlines(std::move(outline_segs), cam, opt.brute);
    const Occluders occ = build_occluders(scene, cam, diagonal, opt.brute);
    st.seconds_clip = since(t0);

    SplitScratch scratch;
    scratch.seen_outlines.reset(outlines.segs.size());
    scratch.seen_tris.reset(occ.tris.size());
    SplitCounts counts;
    std::vector<double> taus;
    for (const ClippedEdge& e : drawn) {
        t0 = Clock::now();
        split_edge(scene, cam, edges, e, outlines, occ, scratch, taus, counts);  // stage 5
        st.seconds_split += since(t0);
        t0 = Clock::now();
        visible_runs(edges, cam, e, occ, taus, opt.keep_hidden, d.lines, st);  // stages 6, 7
        st.seconds_visibility += since(t0);
    }

    st.edges = edges.edges.size();
    for (const Edge& e : edges.edges) {
        ++st.by_kind[size_t(e.kind)];
        st.drawn_edges += e.drawn;
    }
    st.outline_edges = outlines.segs.size();
    st.crossings = counts.crossings;
    st.pierces = counts.pierces;
    st.polylines = d.lines.size();
    for (const Polyline& p : d.lines) st.points += p.points.size();
    return d;
}

}  // namespace lw
