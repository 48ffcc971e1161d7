// Stage 3b: T-junction and crack pairing (CONVENTIONS.md section 4).
// A boundary edge whose midpoint lies on or near another triangle of its
// mesh instance is treated as shared with the nearest such triangle.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <glm/geometric.hpp>

#include "grid.hpp"
#include "parallel.hpp"
#include "stages.hpp"

namespace lw {
namespace {

// Squared distance from p to triangle abc (closest point by Voronoi regions).
double dist2_point_triangle(dvec3 p, dvec3 a, dvec3 b, dvec3 c) {
    const dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    auto d2of = [&](dvec3 q) { const dvec3 r = p - q; return glm::dot(r, r); };
    if (d1 <= 0 && d2 <= 0) return d2of(a);                       // vertex a
    const dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return d2of(b);                      // vertex b
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return d2of(a + ab * (d1 / (d1 - d3)));  // edge ab
    const dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return d2of(c);                      // vertex c
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return d2of(a + ac * (d2 / (d2 - d6)));  // edge ac
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)              // edge bc
        return d2of(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    const double denom = 1.0 / (va + vb + vc);                    // inside the face
    return d2of(a + ab * (vb * denom) + ac * (vc * denom));
}

}  // namespace

std::vector<uint32_t> tjunction_partners(const Scene& scene, const std::vector<BoundaryEdge>& edges, int threads) {
    constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
    // The boundary edges of each instance (counted, then listed in edge order).
    const size_t n_inst = scene.instances.size();
    std::vector<uint32_t> start(n_inst + 1, 0), of_instance(edges.size());
    for (const BoundaryEdge& be : edges) ++start[scene.triangles[be.tri].instance + 1];
    for (size_t i = 0; i < n_inst; ++i) start[i + 1] += start[i];
    {
        std::vector<uint32_t> at(start.begin(), start.end() - 1);
        for (uint32_t k = 0; k < edges.size(); ++k) of_instance[at[scene.triangles[edges[k].tri].instance]++] = k;
    }
    std::vector<uint32_t> todo;
    for (uint32_t ii = 0; ii < n_inst; ++ii)
        if (start[ii + 1] > start[ii]) todo.push_back(ii);
    // Each edge's nearest other triangle of its instance within the
    // tolerance, one instance a chunk: the edges' midpoints in a grid, and
    // every triangle, grown by the tolerance, asks the cells it covers. Each
    // (edge, triangle) pair is measured once; the nearest wins, ties broken
    // by triangle order, so the order of the asking does not matter.
    std::vector<uint32_t> partner(edges.size(), kNone);
    parallel_chunks(todo.size(), threads, 1, [&](int, size_t, size_t lo, size_t hi) {
        std::vector<dvec3> mid;
        std::vector<double> best;
        for (size_t k = lo; k < hi; ++k) {
            const Instance& inst = scene.instances[todo[k]];
            const uint32_t* mine = of_instance.data() + start[todo[k]];
            const size_t n = start[todo[k] + 1] - start[todo[k]];
            const Bounds box = instance_bounds(scene, inst);
            // conv. 4's 1e-4 of the diagonal, or more for quantized data: two
            // vertices each off by position_error move the midpoint and the triangle apart.
            const double tol = std::max(1e-4 * box.diagonal(), 2.0 * inst.position_error);
            mid.resize(n);
            for (size_t e = 0; e < n; ++e)
                mid[e] = 0.5 * (scene.positions[edges[mine[e]].a] + scene.positions[edges[mine[e]].b]);  // midpoint of AB
            best.assign(n, tol * tol);
            Grid3 grid(box.lo, box.hi, inst.triangle_count, 2.0);
            grid.cells.build(grid.cell_count(), n, [&](size_t e, auto emit) { grid.for_box(mid[e], mid[e], emit); });
            for (uint32_t i = 0; i < inst.triangle_count; ++i) {
                const uint32_t tri = inst.first_triangle + i;
                const Triangle& T = scene.triangles[tri];
                const dvec3 p = scene.positions[T.v[0]], q = scene.positions[T.v[1]], r = scene.positions[T.v[2]];
                grid.for_box(glm::min(p, glm::min(q, r)) - dvec3(tol), glm::max(p, glm::max(q, r)) + dvec3(tol), [&](size_t c) {
                    for (const uint32_t* it = grid.cells.begin(c); it != grid.cells.end(c); ++it) {
                        const uint32_t e = *it;
                        if (tri == edges[mine[e]].tri) continue;  // T is not ABC itself
                        const double d2 = dist2_point_triangle(mid[e], p, q, r);
                        // nearest T; ties broken by primitive order, then triangle order
                        uint32_t& best_tri = partner[mine[e]];
                        if (d2 < best[e] || (d2 == best[e] && tri < best_tri)) best[e] = d2, best_tri = tri;
                    }
                });
            }
        }
    });
    return partner;
}

}  // namespace lw
