// The whole pipeline for one camera: the stages in order, each a plain
// function from one data type to the next.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include <glm/geometric.hpp>

#include "dedup.hpp"
#include "inface.hpp"
#include "parallel.hpp"
#include "stages.hpp"

namespace lw {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Runs a stage, recording its seconds for --stats.
template <class Stage>
void timed(double& seconds, Stage&& stage) {
    const auto t0 = Clock::now();
    stage();
    seconds = since(t0);
}


// Stage 6 and 7 for one edge: a ray per piece, then neighbouring pieces of
// equal visibility (or, counting levels, equal level) merged into one polyline.
// `known_hidden`: every piece is hidden (hidden_whole), no ray needed.
void visible_runs(const EdgeSet& edges, const Camera& cam, const ClippedEdge& e, const Occluders& occ,
                  const std::vector<double>& taus, const RenderOptions& opt, bool known_hidden,
                  std::vector<Polyline>& out, RenderStats& stats) {
    const Edge& edge = edges.edges[e.edge];
    const uint32_t* inc = edges.incident.data() + edge.first_incident;
    const bool levels = opt.max_level >= 0;
    auto pixel = [&](double tau) { return e.pa + tau * (e.pb - e.pa); };
    // A run shorter than the SVG's 0.001 px resolution is not drawn.
    auto emit = [&](double t0, double t1, int level) {
        const bool visible = level == 0;
        if (levels ? level < opt.min_level || level > opt.max_level : !(visible || opt.keep_hidden)) return;
        const dvec2 a = pixel(t0), b = pixel(t1);
        if (glm::length(b - a) >= 1e-3) out.push_back({{a, b}, visible, edge.kind, e.edge, levels ? level : -1});
    };
    size_t run_start = 0;
    int run_level = 0;        // 0 visible; without levels 1 hidden
    uint32_t hint = kNoHint;  // the occluder that hid the last hidden piece
    for (size_t i = 0; i + 1 < taus.size(); ++i) {
        const double mid = 0.5 * (taus[i] + taus[i + 1]);  // the piece's midpoint
        const dvec3 P = point_at(cam, e, mid);
        const int level = known_hidden ? 1
                          : levels     ? occlusion_level(occ, P, pixel(mid), inc, edge.incident_count, opt.max_level)
                                       : int(is_hidden(occ, P, pixel(mid), inc, edge.incident_count, hint));
        stats.rays += !known_hidden;
        ++stats.pieces;
        if (i == 0) run_level = level;
        if (level != run_level) {
            emit(taus[run_start], taus[i], run_level);
            run_start = i;
            run_level = level;
        }
    }
    emit(taus[run_start], taus.back(), run_level);
}

// Is the whole drawn part of e behind faces (hidden_whole)?
bool hidden_behind_faces(const EdgeSet& edges, size_t triangle_edges, const ClippedEdge& e, const Occluders& occ,
                         uint32_t& hint) {
    const Edge& edge = edges.edges[e.edge];
    return hidden_whole(occ, edges, triangle_edges, e, e.pa + e.tau0 * (e.pb - e.pa), e.pa + e.tau1 * (e.pb - e.pa),
                        edges.incident.data() + edge.first_incident, edge.incident_count, hint);
}

// Stage 5 seen alone: every piece as a polyline of its own.
void all_pieces(const EdgeSet& edges, const ClippedEdge& e, const std::vector<double>& taus,
                std::vector<Polyline>& out) {
    for (size_t i = 0; i + 1 < taus.size(); ++i)
        out.push_back({{e.pa + taus[i] * (e.pb - e.pa), e.pa + taus[i + 1] * (e.pb - e.pa)}, true,
                       edges.edges[e.edge].kind, e.edge});
}

void finish_stats(const EdgeSet& edges, size_t drawn_in_view, size_t outline_edges, const Scene& scene, Drawing& d) {
    RenderStats& st = d.stats;
    st.triangles = scene.triangles.size();
    st.vertices = scene.positions.size();
    st.edges = edges.edges.size();
    for (const Edge& e : edges.edges) {
        ++st.by_kind[size_t(e.kind)];
        st.drawn_edges += e.drawn;
    }
    st.paired_tjunctions = edges.paired_tjunctions;
    st.outline_edges = outline_edges;
    st.drawn_in_view = drawn_in_view;
    st.polylines = d.lines.size();
    for (const Polyline& p : d.lines) st.points += p.points.size();
}

// Stages 5-7 edge by edge, in fixed chunks on all workers; the chunks'
// results are joined in edge order, so the lines never depend on the thread count.
void split_and_test(const Scene& scene, const Camera& cam, const EdgeSet& edges, const std::vector<ClippedEdge>& drawn,
                    const Outlines& outlines, const Occluders& occ, const RenderOptions& opt, Drawing& d) {
    const int workers = worker_count(opt.threads);
    std::vector<SplitScratch> scratch(static_cast<size_t>(workers));
    for (SplitScratch& s : scratch) {
        s.seen_outlines.reset(outlines.segs.size());
        s.seen_tris.reset(occ.item_count());
    }
    constexpr size_t kChunk = 256;
    std::vector<std::vector<Polyline>> chunk_lines((drawn.size() + kChunk - 1) / kChunk);
    std::vector<RenderStats> chunk_stats(chunk_lines.size());
    std::vector<SplitCounts> chunk_counts(chunk_lines.size());
    std::mutex progress_lock;
    size_t done = 0;
    const size_t triangle_edges = triangle_edge_count(edges);
    parallel_chunks(drawn.size(), workers, kChunk, [&](int w, size_t c, size_t lo, size_t hi) {
        SplitScratch& s = scratch[size_t(w)];
        SplitCounts counts;  // (counted and gathered here, stored once: chunks side by side share cache lines)
        RenderStats stats;
        std::vector<Polyline> lines;
        for (size_t i = lo; i < hi; ++i) {
            if (opt.stage > 3 && opt.max_level < 0 && hidden_behind_faces(edges, triangle_edges, drawn[i], occ, s.cover_hint)) {
                s.taus.assign({drawn[i].tau0, drawn[i].tau1});  // one piece, hidden: no cut can matter
                ++counts.hidden_whole;
                visible_runs(edges, cam, drawn[i], occ, s.taus, opt, true, lines, stats);
                continue;
            }
            split_edge(scene, cam, edges, drawn[i], outlines, occ, s, s.taus, counts);  // split (problem 3)
            if (opt.stage == 3) all_pieces(edges, drawn[i], s.taus, lines);  // --stage 3: the pieces
            else visible_runs(edges, cam, drawn[i], occ, s.taus, opt, false, lines, stats);  // rays (problem 4), merge
        }
        chunk_counts[c] = counts;
        chunk_stats[c] = stats;
        chunk_lines[c] = std::move(lines);
        if (opt.progress) {
            const std::lock_guard<std::mutex> hold(progress_lock);
            done += hi - lo;
            opt.progress(done, drawn.size());
        }
    });
    RenderStats& st = d.stats;
    for (size_t c = 0; c < chunk_lines.size(); ++c) {
        d.lines.insert(d.lines.end(), std::make_move_iterator(chunk_lines[c].begin()),
                       std::make_move_iterator(chunk_lines[c].end()));
        st.crossings += chunk_counts[c].crossings;
        st.crossings_behind += chunk_counts[c].crossings_behind;
        st.pierces += chunk_counts[c].pierces;
        st.band_cuts += chunk_counts[c].band_cuts;
        st.hidden_whole += chunk_counts[c].hidden_whole;
        st.rays += chunk_stats[c].rays;
        st.pieces += chunk_stats[c].pieces;
    }
}

// Stage 1 seen alone: the frame and every vertex's projection (problems 1, 2), no lines.
void project_only(const Scene& scene, const Camera& cam) {
    std::vector<dvec2> pixels(scene.positions.size());
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = to_pixel(cam, scene.positions[i]);
}

// Stage 2 seen alone: every drawn edge, projected and clipped, no hidden-line removal.
void unsplit(const EdgeSet& edges, const std::vector<ClippedEdge>& drawn, Drawing& d) {
    for (const ClippedEdge& e : drawn)
        d.lines.push_back({{e.pa + e.tau0 * (e.pb - e.pa), e.pa + e.tau1 * (e.pb - e.pa)}, true,
                           edges.edges[e.edge].kind, e.edge});
}

// Stage 3: the edges and their kinds, and beside them (side_by_side: both
// with every worker) the intersection lines, which need only the scene; then
// the lines appended after the other edges. `then(edges, workers)` runs on
// the edges' side as soon as they are built.
template <class Then>
EdgeSet edges_beside_intersections(const Scene& scene, const Camera& cam, double diagonal, const RenderOptions& opt,
                                   RenderStats& st, Then&& then) {
    EdgeSet edges;
    IntersectionPieces pieces;
    side_by_side(opt.threads, [&](int workers) {
        timed(st.seconds_edges, [&] {
            edges = build_edges(scene, cam, opt.crease_deg, opt.all_edges, workers);                              // edges
            if (opt.settle_in_face)
                st.in_face_edges = settle_in_face_edges(scene, cam, diagonal, opt.crease_deg, opt.all_edges, edges, workers);  // not in a face
        });
        then(edges, workers);
    }, [&](int workers) {
        if (opt.intersections)
            timed(st.seconds_intersections, [&] {
                pieces = find_intersection_pieces(scene, diagonal, opt.intersection_min_angle_deg,
                                                  opt.intersections_within_surface, workers);                      // where parts cross
            });
    });
    st.intersection_segments = append_intersection_edges(scene, pieces, edges);
    return edges;
}

}  // namespace

EdgeSet render_edges(const Scene& scene, const Camera& cam, double diagonal, const RenderOptions& opt,
                     RenderStats* stats) {
    RenderStats ignored;
    return edges_beside_intersections(scene, cam, diagonal, opt, stats ? *stats : ignored, [](const EdgeSet&, int) {});
}

// The pipeline. Each line is a stage; `timed` records its seconds for --stats.
Drawing render(const Scene& scene, const Camera& cam, const RenderOptions& opt) {
    Drawing d{cam, {}, {}};
    const double diagonal = scene_bounds(scene).diagonal();
    if (opt.stage <= 1) {  // --stage 1: frame and projection only
        timed(d.stats.seconds_clip, [&] { project_only(scene, cam); });
        finish_stats({}, 0, 0, scene, d);
        return d;
    }
    Occluders occ;
    const bool hide = opt.stage >= 3;
    const EdgeSet edges = edges_beside_intersections(scene, cam, diagonal, opt, d.stats, [&](const EdgeSet& e, int workers) {
        if (hide) timed(d.stats.seconds_index, [&] { occ = build_occluders(scene, cam, diagonal, opt.brute, workers, e.drawn_count()); });  // what hides them
    });                                                                                         // edges, kinds, intersection lines
    std::vector<ClippedEdge> drawn, outline_segs;
    timed(d.stats.seconds_clip, [&] { clip_all(scene, cam, edges, diagonal, drawn, outline_segs, opt.threads); });  // clip
    if (!hide) {  // --stage 2: no hidden-line removal
        unsplit(edges, drawn, d);
        finish_stats(edges, drawn.size(), 0, scene, d);
        return d;
    }
    Outlines outlines;
    double seconds_outlines = 0;
    timed(seconds_outlines, [&] { outlines = index_outlines(std::move(outline_segs), cam, opt.brute, opt.threads); });  // what cuts edges
    d.stats.seconds_index += seconds_outlines;
    timed(d.stats.seconds_split_visibility, [&] { split_and_test(scene, cam, edges, drawn, outlines, occ, opt, d); });  // split, visibility, merge
    if (opt.drop_duplicates && opt.stage >= 4) d.stats.duplicate_lines = drop_duplicate_strokes(d.lines);            // no stroke twice
    finish_stats(edges, drawn.size(), outlines.segs.size(), scene, d);
    return d;
}

}  // namespace lw
