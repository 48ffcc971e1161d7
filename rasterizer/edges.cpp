// Stage 3: edges, their adjacency and their kind (CONVENTIONS.md section 4).
// Nothing here depends on the winding of the triangles.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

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
SharedVerdict classify_shared(dvec3 A, dvec3 B, dvec3 Cv, dvec3 Dv, const Camera& cam, double crease_rad) {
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
    // Fold: pi minus the angle between the half-planes at AB.
    const dvec3 ab = glm::normalize(B - A);
    const dvec3 pc = (Cv - A) - ab * glm::dot(Cv - A, ab);
    const dvec3 pd = (Dv - A) - ab * glm::dot(Dv - A, ab);
    const double phi = std::atan2(glm::length(glm::cross(pc, pd)), glm::dot(pc, pd));
    const double fold = M_PI - phi;
    const EdgeKind kind = contour ? EdgeKind::silhouette : fold > crease_rad ? EdgeKind::crease : EdgeKind::wire;
    return {kind, contour || edge_on};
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

}  // namespace

EdgeSet build_edges(const Scene& scene, const Camera& cam, double crease_deg, bool all_edges) {
    const double crease_rad = crease_deg * (M_PI / 180.0);
    // Every triangle side as (min vertex, max vertex) -> triangle, sorted.
    struct Side {
        uint64_t key;
        uint32_t tri;
    };
    std::vector<Side> sides;
    sides.reserve(scene.triangles.size() * 3);
    for (uint32_t t = 0; t < scene.triangles.size(); ++t) {
        const Triangle& T = scene.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = std::min(T.v[k], T.v[(k + 1) % 3]), b = std::max(T.v[k], T.v[(k + 1) % 3]);
            sides.push_back({(uint64_t(a) << 32) | b, t});
        }
    }
    std::sort(sides.begin(), sides.end(),
              [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.tri < y.tri; });

    EdgeSet out;
    std::vector<BoundaryEdge> boundary;
    std::vector<uint32_t> boundary_edge;  // edge index of each boundary entry
    for (size_t lo = 0; lo < sides.size();) {
        size_t hi = lo;
        while (hi < sides.size() && sides[hi].key == sides[lo].key) ++hi;
        Edge e;
        e.a = uint32_t(sides[lo].key >> 32);
        e.b = uint32_t(sides[lo].key);
        e.first_incident = uint32_t(out.incident.size());
        e.incident_count = uint32_t(hi - lo);
        for (size_t i = lo; i < hi; ++i) out.incident.push_back(sides[i].tri);
        const dvec3 A = scene.positions[e.a], B = scene.positions[e.b];
        if (hi - lo == 1) {  // boundary, unless paired below
            e.kind = EdgeKind::boundary;
            e.outline = true;
            boundary.push_back({e.a, e.b, sides[lo].tri});
            boundary_edge.push_back(uint32_t(out.edges.size()));
        } else if (hi - lo == 2) {
            const uint32_t c = third_vertex(scene.triangles[sides[lo].tri], e.a, e.b);
            const uint32_t d = third_vertex(scene.triangles[sides[lo + 1].tri], e.a, e.b);
            const SharedVerdict v = classify_shared(A, B, scene.positions[c], scene.positions[d], cam, crease_rad);
            e.kind = v.kind;
            e.outline = v.outline;
        } else {
            e.kind = EdgeKind::nonmanifold;
            e.outline = true;
        }
        out.edges.push_back(e);
        lo = hi;
    }

    // T-junction and crack edges take the kind a shared edge would (conv. 4).
    const std::vector<uint32_t> partner = tjunction_partners(scene, boundary);
    std::vector<uint32_t> extra_incident(out.edges.size(), std::numeric_limits<uint32_t>::max());
    for (size_t i = 0; i < boundary.size(); ++i) {
        if (partner[i] == std::numeric_limits<uint32_t>::max()) continue;
        Edge& e = out.edges[boundary_edge[i]];
        const dvec3 A = scene.positions[e.a], B = scene.positions[e.b];
        const Triangle& T = scene.triangles[partner[i]];
        const uint32_t c = third_vertex(scene.triangles[boundary[i].tri], e.a, e.b);
        const uint32_t d = farthest_from_line(scene, T, A, B);
        const SharedVerdict v = classify_shared(A, B, scene.positions[c], scene.positions[d], cam, crease_rad);
        e.kind = v.kind;
        e.outline = v.outline;
        extra_incident[boundary_edge[i]] = partner[i];
        ++out.paired_tjunctions;
    }
    // Rebuild the incident lists with the partners added (edge order kept).
    if (out.paired_tjunctions > 0) {
        std::vector<uint32_t> incident;
        incident.reserve(out.incident.size() + out.paired_tjunctions);
        for (size_t i = 0; i < out.edges.size(); ++i) {
            Edge& e = out.edges[i];
            const uint32_t first = uint32_t(incident.size());
            incident.insert(incident.end(), out.incident.begin() + e.first_incident,
                            out.incident.begin() + e.first_incident + e.incident_count);
            if (extra_incident[i] != std::numeric_limits<uint32_t>::max()) incident.push_back(extra_incident[i]);
            e.first_incident = first;
            e.incident_count = uint32_t(incident.size() - first);
        }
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
