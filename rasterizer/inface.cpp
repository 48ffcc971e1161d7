// Stage 3c: boundary edges that lie inside a surface are no feature.
// CAD exports split one face between parts; the edge where they meet is a
// "boundary" of each part's mesh, but the surface goes on across it in a
// triangle of the other part. It then takes the kind a shared edge between
// the two would have: conv. 4's pairing rule, applied across instances
// (within an instance conv. 4 alone decides, in tjunction.cpp).
#include "inface.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "parallel.hpp"

namespace lw {
namespace {

// Where to look across edge AB of triangle ABC: the midpoint stepped out of
// the triangle, in its plane, by a hundredth of |AB| (a face continued by
// another part), and the midpoint itself (conv. 4's T-junction test, here
// against the other parts).
struct Probe {
    uint32_t edge, tri;
    dvec3 A, B, C, Q;
    double tol;
    dvec3 out;  // unit, in ABC's plane, perpendicular to AB, away from C  // how far from Q another triangle's plane may pass
};

uint64_t cell_key(int64_t i, int64_t j, int64_t k) {
    return (uint64_t(i & 0x1fffff) << 42) | (uint64_t(j & 0x1fffff) << 21) | uint64_t(k & 0x1fffff);
}

// Distance from Q to segment UV.
double segment_distance(dvec3 Q, dvec3 U, dvec3 V) {
    const dvec3 d = V - U;
    const double t = std::clamp(glm::dot(Q - U, d) / std::max(glm::dot(d, d), 1e-300), 0.0, 1.0);
    return glm::length(Q - (U + t * d));
}

// Distance from Q to triangle T when at most `tol`, else -1: to its plane
// when Q's foot lies inside it, else to its nearest side.
double across_distance(const Scene& scene, const Triangle& T, dvec3 Q, double tol) {
    const dvec3 P0 = scene.positions[T.v[0]], P1 = scene.positions[T.v[1]], P2 = scene.positions[T.v[2]];
    const dvec3 n = glm::cross(P1 - P0, P2 - P0);
    const double n2 = glm::dot(n, n);
    if (!(n2 > 0.0)) return -1.0;
    const double plane = std::abs(glm::dot(Q - P0, n)) / std::sqrt(n2);
    if (plane > tol) return -1.0;
    // Barycentric coordinates of Q's foot: each sub-triangle's signed area along n.
    const double a0 = glm::dot(glm::cross(P1 - Q, P2 - Q), n), a1 = glm::dot(glm::cross(P2 - Q, P0 - Q), n),
                 a2 = glm::dot(glm::cross(P0 - Q, P1 - Q), n);
    const double d = a0 >= 0 && a1 >= 0 && a2 >= 0
                         ? plane
                         : std::min({segment_distance(Q, P0, P1), segment_distance(Q, P1, P2), segment_distance(Q, P2, P0)});
    return d <= tol ? d : -1.0;
}

// The kind an edge AB shared by ABC and a triangle through D would take:
// silhouette when C and D are on one side of the plane through the eye and
// AB (a contour), crease when the fold exceeds crease_deg, else wire.
EdgeKind shared_kind(dvec3 A, dvec3 B, dvec3 C, dvec3 D, const Camera& cam, double crease_deg) {
    const dvec3 m = cam.orthographic ? glm::cross(B - A, cam.frame.t_hat) : glm::cross(A - cam.frame.C, B - cam.frame.C);
    const double sc = glm::dot(m, C - A), sd = glm::dot(m, D - A);
    if ((sc > 0 && sd > 0) || (sc < 0 && sd < 0)) return EdgeKind::silhouette;
    const dvec3 ab = glm::normalize(B - A);
    const dvec3 pc = (C - A) - ab * glm::dot(C - A, ab), pd = (D - A) - ab * glm::dot(D - A, ab);
    const double phi = std::atan2(glm::length(glm::cross(pc, pd)), glm::dot(pc, pd));  // angle between the half-planes
    return 180.0 - phi * (180.0 / M_PI) > crease_deg ? EdgeKind::crease : EdgeKind::wire;
}

}  // namespace

size_t settle_in_face_edges(const Scene& scene, const Camera& cam, double diagonal, double crease_deg, bool all_edges,
                            EdgeSet& edges, int threads) {
    // The probes: two per boundary edge.
    std::vector<Probe> probes;
    std::vector<Bounds> inst_bounds(scene.instances.size());  // each instance's, made when first asked
    std::vector<char> have_bounds(scene.instances.size(), 0);
    for (uint32_t e = 0; e < edges.edges.size(); ++e) {
        const Edge& E = edges.edges[e];
        if (E.kind != EdgeKind::boundary || E.incident_count != 1) continue;
        const uint32_t t = edges.incident[E.first_incident];
        const Triangle& T = scene.triangles[t];
        uint32_t c = T.v[0];
        for (uint32_t v : T.v)
            if (v != E.a && v != E.b) c = v;
        const dvec3 A = scene.positions[E.a], B = scene.positions[E.b], C = scene.positions[c];
        const dvec3 ab = B - A, n = glm::cross(ab, C - A);
        dvec3 out = glm::cross(ab, n);                        // in the plane, perpendicular to AB
        if (glm::dot(out, C - A) > 0) out = -out;             // away from C
        const double len = glm::length(ab), ol = glm::length(out);
        if (!(len > 0 && ol > 0)) continue;
        const dvec3 Q = 0.5 * (A + B) + out * (0.01 * len / ol);
        probes.push_back({e, t, A, B, C, Q, 1e-3 * len + 1e-5 * diagonal, out / ol});
        if (!have_bounds[T.instance]) inst_bounds[T.instance] = instance_bounds(scene, scene.instances[T.instance]), have_bounds[T.instance] = 1;
        const Bounds& ib = inst_bounds[T.instance];
        probes.push_back({e, t, A, B, C, 0.5 * (A + B), 1e-4 * ib.diagonal(), out / ol});  // conv. 4's tolerance
    }
    if (probes.empty()) return 0;
    // A hash grid of the probes; each triangle looks in the cells its box covers.
    const Bounds box = scene_bounds(scene);
    const double h = std::max(diagonal / 128.0, 1e-300);
    // floor((p - lo)/h) by truncation and a step down (std::floor is a
    // library call on baseline x86-64); the values stay within about 130.
    auto floor64 = [](double v) {
        const int64_t i = int64_t(v);
        return i - int64_t(v < double(i));
    };
    auto cell = [&](dvec3 p) {
        const dvec3 q = (p - box.lo) / h;
        return glm::i64vec3(floor64(q.x), floor64(q.y), floor64(q.z));
    };
    std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
    // Which cells near the scene's box hold probes, one bit a cell: most
    // triangles' cells hold none, and are passed by without a hash lookup.
    constexpr int64_t kPad = 4, kSide = 128 + 2 * kPad;
    std::vector<uint64_t> occupied(size_t(kSide * kSide * kSide + 63) / 64, 0);
    auto bit_of = [&](int64_t i, int64_t j, int64_t k) -> int64_t {  // -1: outside the bitmap
        if (i < -kPad || j < -kPad || k < -kPad || i >= kSide - kPad || j >= kSide - kPad || k >= kSide - kPad) return -1;
        return ((i + kPad) * kSide + (j + kPad)) * kSide + (k + kPad);
    };
    auto may_hold = [&](int64_t i, int64_t j, int64_t k) {
        const int64_t b = bit_of(i, j, k);
        return b < 0 || (occupied[size_t(b) / 64] >> (b % 64) & 1u) != 0;
    };
    for (uint32_t i = 0; i < probes.size(); ++i) {
        const glm::i64vec3 c = cell(probes[i].Q);
        grid[cell_key(c.x, c.y, c.z)].push_back(i);
        if (const int64_t b = bit_of(c.x, c.y, c.z); b >= 0) occupied[size_t(b) / 64] |= uint64_t(1) << (b % 64);
    }
    // For each probe, the nearest continuing triangle (smallest distance, then
    // index): per chunk of triangles, then the chunks' bests in chunk order
    // (the same for any thread count).
    constexpr size_t kChunk = 16384;
    const size_t chunks = (scene.triangles.size() + kChunk - 1) / kChunk;
    std::vector<std::vector<double>> chunk_d(chunks);
    std::vector<std::vector<uint32_t>> chunk_t(chunks);
    parallel_chunks(scene.triangles.size(), threads, kChunk, [&](int, size_t chunk, size_t t_lo, size_t t_hi) {
        std::vector<double>& best_d = chunk_d[chunk];
        std::vector<uint32_t>& best_t = chunk_t[chunk];
        best_d.assign(probes.size(), 1e300);
        best_t.assign(probes.size(), ~0u);
        for (uint32_t t = uint32_t(t_lo); t < t_hi; ++t) {
            const Triangle& T = scene.triangles[t];
            dvec3 lo = scene.positions[T.v[0]], hi = lo;
            for (uint32_t v : T.v) lo = glm::min(lo, scene.positions[v]), hi = glm::max(hi, scene.positions[v]);
            const glm::i64vec3 c0 = cell(lo - dvec3(h * 0.01)), c1 = cell(hi + dvec3(h * 0.01));
            auto visit = [&](const std::vector<uint32_t>& list) {
                for (uint32_t i : list) {
                    const Probe& p = probes[i];
                    // Other parts only: within an instance, conv. 4's pairing (tjunction.cpp) has decided.
                    if (T.instance == scene.triangles[p.tri].instance || glm::any(glm::lessThan(p.Q, lo - p.tol)) || glm::any(glm::greaterThan(p.Q, hi + p.tol))) continue;
                    // It must go on beyond AB: some vertex of it on the far side from C.
                    const dvec3 M = 0.5 * (p.A + p.B);
                    const double beyond = std::max({glm::dot(scene.positions[T.v[0]] - M, p.out), glm::dot(scene.positions[T.v[1]] - M, p.out),
                                                    glm::dot(scene.positions[T.v[2]] - M, p.out)});
                    if (!(beyond > p.tol)) continue;
                    const double d = across_distance(scene, T, p.Q, p.tol);
                    if (d >= 0 && d < best_d[i]) best_d[i] = d, best_t[i] = t;
                }
            };
            const glm::i64vec3 span = c1 - c0 + glm::i64vec3(1);
            if (span.x * span.y * span.z <= int64_t(grid.size())) {
                for (int64_t i = c0.x; i <= c1.x; ++i)
                    for (int64_t j = c0.y; j <= c1.y; ++j)
                        for (int64_t k = c0.z; k <= c1.z; ++k) {
                            if (!may_hold(i, j, k)) continue;
                            auto it = grid.find(cell_key(i, j, k));
                            if (it != grid.end()) visit(it->second);
                        }
            } else {
                for (const auto& [key, list] : grid) visit(list);  // a huge triangle: every probe cell (order does not matter: min)
            }
        }
    });
    std::vector<double> best_d(probes.size(), 1e300);
    std::vector<uint32_t> best_t(probes.size(), ~0u);
    for (size_t c = 0; c < chunks; ++c)
        for (size_t i = 0; i < probes.size(); ++i)
            if (chunk_d[c][i] < best_d[i]) best_d[i] = chunk_d[c][i], best_t[i] = chunk_t[c][i];

    // Each continued edge takes the shared kind.
    size_t settled = 0;
    for (uint32_t i = 0; i < probes.size(); ++i) {
        if (best_t[i] == ~0u) continue;
        const Probe& p = probes[i];
        Edge& E = edges.edges[p.edge];
        if (E.kind != EdgeKind::boundary) continue;  // settled by its other probe
        // The other triangle's vertex farthest from AB stands for its half-plane.
        const Triangle& T = scene.triangles[best_t[i]];
        dvec3 D = scene.positions[T.v[0]];
        const dvec3 ab = glm::normalize(p.B - p.A);
        auto off = [&](dvec3 X) { const dvec3 r = X - p.A; return glm::length(r - ab * glm::dot(r, ab)); };
        for (uint32_t v : T.v)
            if (off(scene.positions[v]) > off(D)) D = scene.positions[v];
        const EdgeKind k = shared_kind(p.A, p.B, p.C, D, cam, crease_deg);
        if (k == EdgeKind::crease) continue;  // a real fold between parts: keep it a boundary
        E.kind = k;
        E.drawn = k != EdgeKind::wire || all_edges;
        settled += k == EdgeKind::wire;
    }
    return settled;
}

}  // namespace lw
