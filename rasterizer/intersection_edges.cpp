// Stage 3d: intersection lines as edges (issue 6; conv. 4, kind
// `intersection`). intersection_segments() finds the straight pieces where
// two triangles cross; each becomes one drawn edge, so clipping, splitting,
// the rays and the merge treat it as any other edge (conv. 5).
#include <algorithm>

#include "intersect.hpp"
#include "stages.hpp"

namespace lw {

std::vector<IntersectionSeg> find_intersection_segments(const Scene& scene, double diagonal, double min_angle_deg,
                                                        bool within_surface, int threads) {
    // conv. 5's contact tolerance: touching is no crossing.
    return intersection_segments(scene, 1e-5 * diagonal, threads, min_angle_deg, within_surface);
}

size_t append_intersection_edges(const Scene& scene, double diagonal, double min_angle_deg, bool within_surface,
                                 int threads, EdgeSet& edges) {
    return append_intersection_edges(scene, find_intersection_segments(scene, diagonal, min_angle_deg, within_surface, threads),
                                     edges);
}

size_t append_intersection_edges(const Scene& scene, const std::vector<IntersectionSeg>& segs, EdgeSet& edges) {
    if (segs.empty()) return 0;
    // Their ends, each distinct point once, in lexicographic order: the
    // pieces of one line meet at bit-identical points, which then share a
    // vertex id; A < B gives a < b.
    auto lex_less = [](dvec3 p, dvec3 q) { return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.z < q.z; };
    std::vector<dvec3> ends;
    ends.reserve(2 * segs.size());
    for (const IntersectionSeg& s : segs) ends.push_back(s.A), ends.push_back(s.B);
    std::sort(ends.begin(), ends.end(), lex_less);
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    const uint32_t base = uint32_t(scene.positions.size() + edges.points.size());
    auto id_of = [&](dvec3 p) { return base + uint32_t(std::lower_bound(ends.begin(), ends.end(), p, lex_less) - ends.begin()); };
    // One edge a piece: drawn, no outline, its two triangles incident.
    edges.edges.reserve(edges.edges.size() + segs.size());
    for (const IntersectionSeg& s : segs) {
        Edge e;
        e.a = id_of(s.A);
        e.b = id_of(s.B);
        e.kind = EdgeKind::intersection;
        e.drawn = true;
        e.outline = false;
        e.first_incident = uint32_t(edges.incident.size());
        e.incident_count = 2;
        edges.incident.push_back(s.tri[0]);
        edges.incident.push_back(s.tri[1]);
        edges.edges.push_back(e);
    }
    edges.points.insert(edges.points.end(), ends.begin(), ends.end());
    return segs.size();
}

}  // namespace lw
