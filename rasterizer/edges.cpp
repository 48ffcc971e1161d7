// Stage 3: edges, their adjacency and their kind (CONVENTIONS.md section 4).
// Nothing here depends on the winding of the triangles.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "parallel.hpp"
#include "stages.hpp"

namespace lw {

const char* kind_name(EdgeKind k) {
    switch (k) {
        case EdgeKind::boundary: return "boundary";
        case EdgeKind::nonmanifold: return "nonmanifold";
        case EdgeKind::silhouette: return "silhouette";
        case EdgeKind::crease: return "crease";
        case EdgeKind::line: return "line";
        case EdgeKind::intersection: return "intersection";
        case EdgeKind::wire: return "wire";
    }
    return "wire";
}

namespace {

// The vertex of triangle t that is neither a nor b.
uint32_t third_vertex(const Triangle& t, uint32_t a, uint32_t b) {
    for (uint32_t v : t.v)
        if (v != a && v != b) return v;
    return t.v[0];
}

struct SharedVerdict {
    EdgeKind kind;
    bool outline;
};

// Edge AB between half-planes ABC and ABD: fold and contour tests.
// The direction (cos, sin) of pi - crease: folds beyond the crease angle
// have their phi on the near side of it.
dvec2 crease_direction(double crease_deg) {
    const double limit = M_PI - crease_deg * (M_PI / 180.0);
    return {std::cos(limit), std::sin(limit)};
}

SharedVerdict classify_shared(dvec3 A, dvec3 B, dvec3 Cv, dvec3 Dv, const Camera& cam, dvec2 crease_dir) {
    // Contour: C and D strictly on one side of the plane through the eye and
    // AB (orthographic: the plane through AB containing t^).
    const dvec3 eye = cam.frame.C;
    const dvec3 m = cam.orthographic ? glm::cross(B - A, cam.frame.t_hat) : glm::cross(A - eye, B - eye);
    const double sc = glm::dot(m, Cv - A), sd = glm::dot(m, Dv - A);
    const bool contour = (sc > 0 && sd > 0) || (sc < 0 && sd < 0);
    // Seen exactly edge-on (to rounding): still an outline for splitting (conv. 5).
    const double mlen = glm::length(m);
    const bool edge_on = std::abs(sc) <= 1e-9 * mlen * glm::length(Cv - A) ||
                         std::abs(sd) <= 1e-9 * mlen * glm::length(Dv - A);
    if (contour) return {EdgeKind::silhouette, true};
    // Fold: pi minus the angle phi between the half-planes at AB; a crease
    // when fold > crease, i.e. phi < pi - crease: the direction (cos phi,
    // sin phi) lies clockwise of (cos(pi - crease), sin(pi - crease)).
    const dvec3 ab = glm::normalize(B - A);
    const dvec3 pc = (Cv - A) - ab * glm::dot(Cv - A, ab);
    const dvec3 pd = (Dv - A) - ab * glm::dot(Dv - A, ab);
    const double x = glm::dot(pc, pd), y = glm::length(glm::cross(pc, pd));  // phi = atan2(y, x)
    const bool crease = crease_dir.x * y - crease_dir.y * x < 0.0;
    return {crease ? EdgeKind::crease : EdgeKind::wire, edge_on};
}

// Vertex of triangle T farthest from the line AB.
uint32_t farthest_from_line(const Scene& scene, const Triangle& T, dvec3 A, dvec3 B) {
    const dvec3 ab = glm::normalize(B - A);
    uint32_t best = T.v[0];
    double best_d = -1;
    for (uint32_t v : T.v) {
        const dvec3 p = scene.positions[v] - A;
        const double d = glm::length(p - ab * glm::dot(p, ab));
        if (d > best_d) { best_d = d; best = v; }
    }
    return best;
}

// Every triangle side grouped by its (min, max) vertex pair, pairs in
// ascending order, each pair's triangles in ascending order: a counting sort
// on the smaller vertex, then a small sort within each vertex's bucket (side
// by side, a range of vertices a chunk). The incident lists are the sorted
// sides' triangles, in order.
void group_sides(const Scene& scene, EdgeSet& out, int threads) {
    const size_t nv = scene.positions.size(), nt = scene.triangles.size();
    std::vector<uint32_t> start(nv + 1, 0);
    for (const Triangle& T : scene.triangles)
        for (int k = 0; k < 3; ++k) ++start[std::min(T.v[k], T.v[(k + 1) % 3]) + 1];
    for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    struct Side {
        uint32_t other, tri;
    };
    std::vector<Side> sides(3 * nt);
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t t = 0; t < nt; ++t) {
        const Triangle& T = scene.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = std::min(T.v[k], T.v[(k + 1) % 3]), b = std::max(T.v[k], T.v[(k + 1) % 3]);
            sides[fill[a]++] = {b, t};
        }
    }
    // Each chunk of vertices: its buckets sorted and its pairs counted, then
    // its edges written from the first slot the chunks before it leave.
    constexpr size_t kVertices = 4096;
    const size_t chunks = (nv + kVertices - 1) / kVertices;
    std::vector<uint32_t> first_edge(chunks + 1, 0);
    parallel_chunks(nv, threads, kVertices, [&](int, size_t k, size_t v0, size_t v1) {
        uint32_t n = 0;
        for (size_t a = v0; a < v1; ++a) {
            Side* lo = sides.data() + start[a];
            Side* hi = sides.data() + start[a + 1];
            // Triangles were filled in order, so a stable sort on the other vertex
            // keeps them ascending: an insertion sort for the usual small bucket
            // (no buffer to allocate), std::stable_sort for a big fan.
            if (hi - lo > 32) std::stable_sort(lo, hi, [](const Side& x, const Side& y) { return x.other < y.other; });
            else for (Side* i = lo + (lo < hi); i < hi; ++i) {
                const Side x = *i;
                Side* j = i;
                for (; j > lo && j[-1].other > x.other; --j) *j = j[-1];
                *j = x;
            }
            for (const Side* g = lo; g < hi; ++g) n += g == lo || g->other != g[-1].other;
        }
        first_edge[k + 1] = n;
    });
    for (size_t k = 0; k < chunks; ++k) first_edge[k + 1] += first_edge[k];
    out.edges.resize(first_edge[chunks]);
    out.incident.resize(sides.size());
    parallel_chunks(nv, threads, kVertices, [&](int, size_t k, size_t v0, size_t v1) {
        Edge* e = out.edges.data() + first_edge[k];
        for (size_t j = start[v0]; j < start[v1]; ++j) out.incident[j] = sides[j].tri;
        for (size_t a = v0; a < v1; ++a) {
            const Side* hi = sides.data() + start[a + 1];
            for (const Side* g = sides.data() + start[a]; g < hi;) {
                const Side* h = g;
                while (h < hi && h->other == g->other) ++h;
                e->a = uint32_t(a);
                e->b = g->other;
                e->first_incident = uint32_t(g - sides.data());
                e->incident_count = uint32_t(h - g);
                ++e;
                g = h;
            }
        }
    });
}

}  // namespace

EdgeSet build_edges(const Scene& scene, const Camera& cam, double crease_deg, bool all_edges, int threads) {
    const dvec2 crease_dir = crease_direction(crease_deg);
    EdgeSet out;
    group_sides(scene, out, threads);

    // Kind and outline of every edge from its triangles, in parallel.
    parallel_chunks(out.edges.size(), threads, 1 << 14, [&](int, size_t, size_t lo, size_t hi) {
        for (size_t i = lo; i < hi; ++i) {
            Edge& e = out.edges[i];
            const uint32_t* inc = out.incident.data() + e.first_incident;
            if (e.incident_count == 1) {  // boundary, unless paired below
                e.kind = EdgeKind::boundary;
                e.outline = true;
            } else if (e.incident_count == 2) {
                const uint32_t c = third_vertex(scene.triangles[inc[0]], e.a, e.b);
                const uint32_t d = third_vertex(scene.triangles[inc[1]], e.a, e.b);
                const SharedVerdict v = classify_shared(scene.positions[e.a], scene.positions[e.b],
                                                        scene.positions[c], scene.positions[d], cam, crease_dir);
                e.kind = v.kind;
                e.outline = v.outline;
            } else {
                e.kind = EdgeKind::nonmanifold;
                e.outline = true;
            }
        }
    });
    std::vector<BoundaryEdge> boundary;
    std::vector<uint32_t> boundary_edge;  // edge index of each boundary entry
    for (uint32_t i = 0; i < out.edges.size(); ++i)
        if (out.edges[i].incident_count == 1) {
            boundary.push_back({out.edges[i].a, out.edges[i].b, out.incident[out.edges[i].first_incident]});
            boundary_edge.push_back(i);
        }

    // T-junction and crack edges take the kind a shared edge would (conv. 4).
    const std::vector<uint32_t> partner = tjunction_partners(scene, boundary, threads);
    std::vector<uint32_t> extra_incident(out.edges.size(), std::numeric_limits<uint32_t>::max());
    for (size_t i = 0; i < boundary.size(); ++i) {
        if (partner[i] == std::numeric_limits<uint32_t>::max()) continue;
        Edge& e = out.edges[boundary_edge[i]];
        const dvec3 A = scene.positions[e.a], B = scene.positions[e.b];
        const Triangle& T = scene.triangles[partner[i]];
        const uint32_t c = third_vertex(scene.triangles[boundary[i].tri], e.a, e.b);
        const uint32_t d = farthest_from_line(scene, T, A, B);
        const SharedVerdict v = classify_shared(A, B, scene.positions[c], scene.positions[d], cam, crease_dir);
        e.kind = v.kind;
        e.outline = v.outline;
        extra_incident[boundary_edge[i]] = partner[i];
        ++out.paired_tjunctions;
    }
    // Rebuild the incident lists with the partners added (edge order kept):
    // each list moves on by the partners before it, then is copied, side by side.
    if (out.paired_tjunctions > 0) {
        constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
        std::vector<uint32_t> incident(out.incident.size() + out.paired_tjunctions), first(out.edges.size());
        uint32_t added = 0;
        for (size_t i = 0; i < out.edges.size(); ++i) {
            first[i] = out.edges[i].first_incident + added;
            added += extra_incident[i] != kNone;
        }
        parallel_chunks(out.edges.size(), threads, 1 << 14, [&](int, size_t, size_t lo, size_t hi) {
            for (size_t i = lo; i < hi; ++i) {
                Edge& e = out.edges[i];
                std::copy_n(out.incident.begin() + e.first_incident, e.incident_count, incident.begin() + first[i]);
                e.first_incident = first[i];
                if (extra_incident[i] != kNone) incident[first[i] + e.incident_count++] = extra_incident[i];
            }
        });
        out.incident.swap(incident);
    }

    // glTF line primitives: drawn, never occluders.
    for (const Segment& s : scene.lines) {
        Edge e;
        e.a = s.v[0];
        e.b = s.v[1];
        e.kind = EdgeKind::line;
        e.first_incident = uint32_t(out.incident.size());
        out.edges.push_back(e);
    }
    for (Edge& e : out.edges) e.drawn = all_edges || e.kind != EdgeKind::wire;
    return out;
}

}  // namespace lw
