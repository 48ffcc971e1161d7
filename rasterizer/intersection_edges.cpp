// Stage 3d: intersection lines as edges (issue 6; conv. 4, kind
// `intersection`). intersection_segments() finds the straight pieces where
// two triangles cross; each becomes one drawn edge, so clipping, splitting,
// the rays and the merge treat it as any other edge (conv. 5).
#include <algorithm>

#include "intersect.hpp"
#include "stages.hpp"

namespace lw {

IntersectionPieces find_intersection_pieces(const Scene& scene, double diagonal, double min_angle_deg,
                                            bool within_surface, int threads) {
    IntersectionPieces out;
    // conv. 5's contact tolerance: touching is no crossing.
    out.segs = intersection_segments(scene, 1e-5 * diagonal, threads, min_angle_deg, within_surface);
    // Their ends, each distinct point once, in lexicographic order: the
    // pieces of one line meet at bit-identical points, which then share a
    // vertex id; A < B gives a < b.
    auto lex_less = [](dvec3 p, dvec3 q) { return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.z < q.z; };
    out.ends.reserve(2 * out.segs.size());
    for (const IntersectionSeg& s : out.segs) out.ends.push_back(s.A), out.ends.push_back(s.B);
    std::sort(out.ends.begin(), out.ends.end(), lex_less);
    out.ends.erase(std::unique(out.ends.begin(), out.ends.end()), out.ends.end());
    auto id_of = [&](dvec3 p) { return uint32_t(std::lower_bound(out.ends.begin(), out.ends.end(), p, lex_less) - out.ends.begin()); };
    out.end_ids.reserve(2 * out.segs.size());
    for (const IntersectionSeg& s : out.segs) out.end_ids.push_back(id_of(s.A)), out.end_ids.push_back(id_of(s.B));
    return out;
}

size_t append_intersection_edges(const Scene& scene, double diagonal, double min_angle_deg, bool within_surface,
                                 int threads, EdgeSet& edges) {
    return append_intersection_edges(scene, find_intersection_pieces(scene, diagonal, min_angle_deg, within_surface, threads),
                                     edges);
}

size_t append_intersection_edges(const Scene& scene, const IntersectionPieces& pieces, EdgeSet& edges) {
    if (pieces.segs.empty()) return 0;
    // The ends become points after the scene's and the edges' own.
    const uint32_t base = uint32_t(scene.positions.size() + edges.points.size());
    // One edge a piece: drawn, no outline, its two triangles incident.
    edges.edges.reserve(edges.edges.size() + pieces.segs.size());
    edges.incident.reserve(edges.incident.size() + 2 * pieces.segs.size());
    for (size_t i = 0; i < pieces.segs.size(); ++i) {
        Edge e;
        e.a = base + pieces.end_ids[2 * i];
        e.b = base + pieces.end_ids[2 * i + 1];
        e.kind = EdgeKind::intersection;
        e.drawn = true;
        e.outline = false;
        e.first_incident = uint32_t(edges.incident.size());
        e.incident_count = 2;
        edges.incident.push_back(pieces.segs[i].tri[0]);
        edges.incident.push_back(pieces.segs[i].tri[1]);
        edges.edges.push_back(e);
    }
    edges.points.insert(edges.points.end(), pieces.ends.begin(), pieces.ends.end());
    return pieces.segs.size();
}

}  // namespace lw
