// Intersection lines (issue 6): triangle pairs that cross, found through a
// uniform grid over the triangles' boxes (broad phase) and cut by Möller's
// interval method in double (narrow phase), then chained by shared ends.
#include "intersect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "grid.hpp"
#include "parallel.hpp"

namespace lw {
namespace {

// Planes nearer parallel than this sine give nothing (contact, not crossing).
constexpr double kMinSine = 1e-9;

bool lex_less(dvec3 a, dvec3 b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// A triangle's corners, vertex indices and unit normal n; its plane passes
// through P[0].
struct Tri {
    dvec3 P[3];
    dvec3 n;
    uint32_t v[3];
};
// Triangle t with the unit normal n (made by tri_of, or kept from it).
Tri tri_with_normal(const Scene& scene, uint32_t t, dvec3 n) {
    const Triangle& T = scene.triangles[t];
    return {{scene.positions[T.v[0]], scene.positions[T.v[1]], scene.positions[T.v[2]]}, n, {T.v[0], T.v[1], T.v[2]}};
}
Tri tri_of(const Scene& scene, uint32_t t) {
    Tri r = tri_with_normal(scene, t, dvec3(0.0));
    r.n = glm::normalize(glm::cross(r.P[1] - r.P[0], r.P[2] - r.P[0]));
    return r;
}

// Each triangle's connected surface: the smallest triangle index linked to
// it through shared vertices (union-find over the vertices).
std::vector<uint32_t> surfaces(const Scene& scene) {
    std::vector<uint32_t> parent(scene.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const Triangle& t : scene.triangles)
        for (int k = 1; k < 3; ++k) {
            const uint32_t a = root(t.v[0]), b = root(t.v[k]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    // Named by the first triangle that reaches each root.
    std::vector<uint32_t> name(scene.positions.size(), ~0u), out(scene.triangles.size());
    for (uint32_t i = 0; i < out.size(); ++i) {
        uint32_t& n = name[root(scene.triangles[i].v[0])];
        if (n == ~0u) n = i;
        out[i] = n;
    }
    return out;
}

bool shares_vertex(const uint32_t a[3], const uint32_t b[3]) {
    return a[0] == b[0] || a[0] == b[1] || a[0] == b[2] || a[1] == b[0] || a[1] == b[1] || a[1] == b[2] ||
           a[2] == b[0] || a[2] == b[1] || a[2] == b[2];
}

// Signed distances of triangle t's corners to the plane of triangle p;
// false when t lies on one side of it within tol (contact, not crossing).
bool straddles(const Tri& t, const Tri& p, double tol, double d[3]) {
    for (int k = 0; k < 3; ++k) d[k] = glm::dot(p.n, t.P[k] - p.P[0]);
    return !((d[0] >= -tol && d[1] >= -tol && d[2] >= -tol) || (d[0] <= tol && d[1] <= tol && d[2] <= tol));
}

// Where triangle t, straddling a plane at distances d, meets it: the two
// points of its boundary on it. An edge is always cut from its lower vertex
// index, so two triangles that share it get bit-identical points and their
// pieces chain exactly.
void plane_cut(const Tri& t, const double d[3], dvec3 cut[2]) {
    int m = 0;
    for (int k = 0; k < 3; ++k)
        if (d[k] == 0.0) cut[m++] = t.P[k];  // a vertex on the plane
    for (int k = 0; k < 3 && m < 2; ++k) {
        int a = k, b = k == 2 ? 0 : k + 1;
        if (d[a] == 0.0 || d[b] == 0.0 || (d[a] < 0) == (d[b] < 0)) continue;
        if (t.v[b] < t.v[a]) std::swap(a, b);
        cut[m++] = t.P[a] + (t.P[b] - t.P[a]) * (d[a] / (d[a] - d[b]));  // the edge's crossing
    }
    // (One corner beyond tol on each side: always two points.)
}

// Möller's test for two triangles: each one's cut by the other's plane is
// an interval of the planes' line D = n0 x n1; the segment is the
// intervals' overlap, its ends the cut points that bound it.
bool cross_pair(const Tri& t0, const Tri& t1, double tol, double sine2, dvec3& A, dvec3& B) {
    double d1[3], d0[3];
    if (!straddles(t1, t0, tol, d1) || !straddles(t0, t1, tol, d0)) return false;
    const dvec3 D = glm::cross(t0.n, t1.n);
    if (glm::dot(D, D) < std::max(kMinSine * kMinSine, sine2)) return false;  // (nearly) parallel planes
    dvec3 c0[2], c1[2];
    plane_cut(t0, d0, c0);
    plane_cut(t1, d1, c1);
    double s0[2] = {glm::dot(D, c0[0]), glm::dot(D, c0[1])}, s1[2] = {glm::dot(D, c1[0]), glm::dot(D, c1[1])};
    if (s0[0] > s0[1]) std::swap(c0[0], c0[1]), std::swap(s0[0], s0[1]);
    if (s1[0] > s1[1]) std::swap(c1[0], c1[1]), std::swap(s1[0], s1[1]);
    // The overlap [max of the lows, min of the highs].
    const bool lo0 = s0[0] >= s1[0], hi0 = s0[1] <= s1[1];
    if ((hi0 ? s0[1] : s1[1]) <= (lo0 ? s0[0] : s1[0])) return false;
    A = lo0 ? c0[0] : c1[0];
    B = hi0 ? c0[1] : c1[1];
    if (glm::length(B - A) < tol) return false;  // a hair: dropped
    if (lex_less(B, A)) std::swap(A, B);
    return true;
}

// Floats no greater / no less than x (rounding moves by at most 2^-24 |x|).
float float_down(double x) { return float(x - (std::abs(x) * 0x1p-20 + 1e-30)); }
float float_up(double x) { return float(x + (std::abs(x) * 0x1p-20 + 1e-30)); }

// A triangle's box grown by the tolerance, rounded outwards.
struct Box {
    float lo[3], hi[3];
};

// A box's cells on each axis: lo[k] .. hi[k].
struct Span {
    int16_t lo[3], hi[3];
};

// A uniform grid of cubic cells (at most 1024 a side) with flat cell lists:
// cell c holds items[start[c] .. start[c+1]), ascending.
struct TriGrid {
    double lo[3] = {0, 0, 0}, h = 1, inv_h = 1;  // (1/h: a product per coordinate, not a division)
    int n[3] = {1, 1, 1};
    std::vector<Span> spans;  // each item's cells
    std::vector<uint32_t> start, items;

    // (x >= lo[k] for every box corner: truncation is the floor. Any
    // monotonic binning finds every pair once: the spans use the same one.)
    // (Clamped before converting: a box corner beyond the float range is
    // infinite, and inf - inf or inf * 0 is NaN, which goes to cell 0.)
    int16_t index(float x, int k) const {
        const double v = (double(x) - lo[k]) * inv_h;
        return int16_t(v >= double(n[k] - 1) ? n[k] - 1 : v > 0.0 ? int(v) : 0);
    }
    size_t cell(int x, int y, int z) const { return (size_t(z) * n[1] + y) * n[0] + x; }
    size_t cells() const { return size_t(n[0]) * n[1] * n[2]; }
    template <class F>
    void for_span(const Span& s, F&& f) const {
        for (int z = s.lo[2]; z <= s.hi[2]; ++z)
            for (int y = s.lo[1]; y <= s.hi[1]; ++y)
                for (int x = s.lo[0]; x <= s.hi[0]; ++x) f(cell(x, y, z));
    }
};

// Cells about twice the median triangle's longest side, but no more cells
// than about 4 a triangle.
TriGrid make_grid(const std::vector<Box>& boxes, int threads) {
    TriGrid g;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    std::vector<float> side(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
        float s = 0;
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], double(boxes[i].lo[k]));
            hi[k] = std::max(hi[k], double(boxes[i].hi[k]));
            s = std::max(s, boxes[i].hi[k] - boxes[i].lo[k]);
        }
        side[i] = s;
    }
    std::nth_element(side.begin(), side.begin() + side.size() / 2, side.end());
    const double ext[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    const double longest = std::max({ext[0], ext[1], ext[2], 1e-300});
    const double volume = std::max(ext[0], longest * 1e-3) * std::max(ext[1], longest * 1e-3) *
                          std::max(ext[2], longest * 1e-3);
    g.h = std::max({2.0 * side[side.size() / 2], std::cbrt(volume / (4.0 * double(boxes.size()))), longest / 1024.0});
    g.inv_h = 1.0 / g.h;
    for (int k = 0; k < 3; ++k) {
        g.lo[k] = lo[k];
        const double cells = std::ceil(ext[k] / g.h);  // (NaN for infinite boxes: one cell)
        g.n[k] = cells >= 1024.0 ? 1024 : cells > 1.0 ? int(cells) : 1;
    }
    // Each item's cells, then the cell lists in two passes (count, then
    // fill): each worker takes a contiguous range of items and writes at
    // offsets fixed by the ranges before it, so the lists are the same for
    // any thread count.
    const size_t N = boxes.size();
    g.spans.resize(N);
    const size_t workers = std::clamp<size_t>(N / 16384, 1, size_t(worker_count(threads)));
    const size_t range = (N + workers - 1) / workers;
    std::vector<std::vector<uint32_t>> count(workers, std::vector<uint32_t>(g.cells(), 0));
    parallel_chunks(N, int(workers), range, [&](int, size_t w, size_t lo, size_t hi) {  // chunk w: worker w's range
        for (size_t i = lo; i < hi; ++i) {
            for (int k = 0; k < 3; ++k) {
                g.spans[i].lo[k] = g.index(boxes[i].lo[k], k);
                g.spans[i].hi[k] = g.index(boxes[i].hi[k], k);
            }
            g.for_span(g.spans[i], [&](size_t c) { ++count[w][c]; });
        }
    });
    g.items.resize(offsets_from_counts(count, g.start, g.cells()));  // count[w][c]: where worker w writes in cell c
    parallel_chunks(N, int(workers), range, [&](int, size_t w, size_t lo, size_t hi) {
        for (size_t i = lo; i < hi; ++i) g.for_span(g.spans[i], [&](size_t c) { g.items[count[w][c]++] = uint32_t(i); });
    });
    return g;
}

// sin^2 of an angle in degrees, clamped to [0, 90].
double min_sine2(double deg) {
    const double s = std::sin(std::clamp(deg, 0.0, 90.0) * (M_PI / 180.0));
    return s * s;
}

// A key that sorts as the float x does (then by i).
uint64_t sort_key(float x, uint32_t i) { return (uint64_t(float_order(x)) << 32) | i; }

}  // namespace

bool triangle_crossing(const Scene& scene, uint32_t t0, uint32_t t1, double tolerance, IntersectionSeg& out,
                       double min_angle_deg) {
    if (t1 < t0) std::swap(t0, t1);
    const Tri a = tri_of(scene, t0), b = tri_of(scene, t1);
    const double tol = std::max(tolerance, 0.0);
    if (t0 == t1 || shares_vertex(a.v, b.v) || !cross_pair(a, b, tol, min_sine2(min_angle_deg), out.A, out.B)) return false;
    out.tri[0] = t0;
    out.tri[1] = t1;
    return true;
}

std::vector<IntersectionSeg> intersection_segments(const Scene& scene, double tolerance, int threads,
                                                   double min_angle_deg, bool within_surface) {
    const size_t N = scene.triangles.size();
    const double tol = std::max(tolerance, 0.0), sine2 = min_sine2(min_angle_deg);
    if (N < 2) return {};
    // The connected surface of each triangle (all 0 when within_surface):
    // one surface in all has nothing to cross.
    const std::vector<uint32_t> surface = within_surface ? std::vector<uint32_t>(N, 0) : surfaces(scene);
    if (!within_surface && std::all_of(surface.begin(), surface.end(), [&](uint32_t s) { return s == surface[0]; }))
        return {};
    // Each triangle's unit normal and grown box (its corners are read from
    // the scene when a pair is tested: 24 bytes a triangle kept, not 112).
    std::vector<dvec3> normal(N);
    std::vector<Box> boxes(N);
    parallel_chunks(N, threads, 8192, [&](int, size_t, size_t lo, size_t hi) {
        for (size_t i = lo; i < hi; ++i) {
            const Tri t = tri_of(scene, uint32_t(i));
            normal[i] = t.n;
            const dvec3* P = t.P;
            for (int k = 0; k < 3; ++k) {
                boxes[i].lo[k] = float_down(std::min({P[0][k], P[1][k], P[2][k]}) - tol);
                boxes[i].hi[k] = float_up(std::max({P[0][k], P[1][k], P[2][k]}) + tol);
            }
        }
    });
    // Triangles ranked by their boxes' low x, so that every cell list (filled
    // in rank order) comes out sorted for a sweep along x.
    std::vector<uint64_t> keys(N);
    for (uint32_t i = 0; i < N; ++i) keys[i] = sort_key(boxes[i].lo[0], i);
    sort_indexed_keys(keys);
    std::vector<uint32_t> by_x(N);
    std::vector<Box> ranked(N);
    for (size_t r = 0; r < N; ++r) ranked[r] = boxes[by_x[r] = uint32_t(keys[r])];
    const TriGrid grid = make_grid(ranked, threads);
    // Pairs met in a cell, each tested only in the cell holding the low
    // corner of the two boxes' overlap: on every axis, one of the two boxes
    // starts in this cell. Results per chunk of cells.
    struct Item {
        uint32_t tri, v[3], surface;
    };
    std::vector<Item> ranked_items(N);  // by rank
    for (size_t r = 0; r < N; ++r) {
        const uint32_t t = by_x[r];
        const Triangle& T = scene.triangles[t];
        ranked_items[r] = {t, {T.v[0], T.v[1], T.v[2]}, within_surface ? 0u : surface[t]};
    }
    constexpr size_t kChunk = 512;
    std::vector<std::vector<IntersectionSeg>> found((grid.cells() + kChunk - 1) / kChunk);
    parallel_chunks(grid.cells(), threads, kChunk, [&](int, size_t chunk, size_t c_lo, size_t c_hi) {
        std::vector<IntersectionSeg> out;  // (moved to its slot at the end: the slots' headers share cache lines)
        std::vector<Item> items;
        std::vector<float> xlo, xhi, ylo, yhi, zlo, zhi;  // the cell's boxes, in rank order
        std::vector<uint32_t> sy, sz, surf;               // 1: the box starts in this cell on y / z; its surface
        std::vector<uint32_t> hit, near;                  // boxes overlapping box p
        std::vector<uint32_t> side[2];                    // a two-surface cell's boxes, by surface
        for (size_t c = c_lo; c < c_hi; ++c) {
            const uint32_t k = grid.start[c + 1] - grid.start[c];
            if (k < 2) continue;
            if (!within_surface) {  // one surface here: nothing crosses (most cells; no need to gather them)
                const uint32_t* cell_items = grid.items.data() + grid.start[c];
                const uint32_t s0 = ranked_items[cell_items[0]].surface;
                uint32_t q = 1;
                while (q < k && ranked_items[cell_items[q]].surface == s0) ++q;
                if (q == k) continue;
            }
            const int here[3] = {int(c % grid.n[0]), int(c / grid.n[0] % grid.n[1]), int(c / grid.n[0] / grid.n[1])};
            items.resize(k);
            for (auto* v : {&xlo, &xhi, &ylo, &yhi, &zlo, &zhi}) v->resize(k);
            for (auto* v : {&sy, &sz, &surf, &hit, &near}) v->resize(k);
            uint32_t first_x = 0;  // boxes [0, first_x) start left of this cell (ranked by low x)
            bool mixed = within_surface;  // pairs to test here: more than one surface, or any pair
            for (uint32_t q = 0; q < k; ++q) {
                const uint32_t r = grid.items[grid.start[c] + q];
                const Box& b = ranked[r];
                xlo[q] = b.lo[0], xhi[q] = b.hi[0], ylo[q] = b.lo[1], yhi[q] = b.hi[1], zlo[q] = b.lo[2], zhi[q] = b.hi[2];
                items[q] = ranked_items[r];
                first_x += grid.spans[r].lo[0] != here[0];
                sy[q] = grid.spans[r].lo[1] == here[1];
                sz[q] = grid.spans[r].lo[2] == here[2];
                surf[q] = items[q].surface;
                mixed |= surf[q] != surf[0];
            }
            if (!mixed) continue;  // one surface: nothing crosses
            // With exactly two surfaces here (the usual mixed cell), each box
            // is swept against the other surface's boxes only: side[0] and
            // side[1] hold each surface's boxes in rank order.
            bool two = !within_surface;
            uint32_t second = ~0u;
            side[0].clear(), side[1].clear();
            for (uint32_t q = 0; q < k && two; ++q) {
                if (surf[q] == surf[0]) side[0].push_back(q);
                else if (second == ~0u || surf[q] == second) second = surf[q], side[1].push_back(q);
                else two = false;
            }
            // Sweep along x: the boxes after p that start in this cell and
            // before p ends on x, tested on y and z (and for starting here)
            // without branches, then gathered.
            for (uint32_t p = 0; p < k; ++p) {
                const uint32_t from = std::max(p + 1, first_x);
                if (from >= k) break;
                const float y0 = ylo[p], y1 = yhi[p], z0 = zlo[p], z1 = zhi[p];
                const uint32_t py = sy[p], pz = sz[p], ps = surf[p];
                uint32_t m = 0;
                if (two) {
                    const std::vector<uint32_t>& other = side[ps == surf[0] ? 1 : 0];
                    for (auto it = std::lower_bound(other.begin(), other.end(), from); it != other.end() && xlo[*it] <= xhi[p]; ++it) {
                        const uint32_t q = *it;
                        near[m] = q;
                        m += uint32_t(ylo[q] <= y1) & uint32_t(yhi[q] >= y0) & uint32_t(zlo[q] <= z1) &
                             uint32_t(zhi[q] >= z0) & (py | sy[q]) & (pz | sz[q]);
                    }
                } else {
                    // (Low x ascends: the boxes up to the first that starts past p's end.)
                    const uint32_t end = uint32_t(std::upper_bound(xlo.begin() + from, xlo.begin() + k, xhi[p]) - xlo.begin());
                    for (uint32_t q = from; q < end; ++q)
                        hit[q] = uint32_t(ylo[q] <= y1) & uint32_t(yhi[q] >= y0) & uint32_t(zlo[q] <= z1) &
                                 uint32_t(zhi[q] >= z0) & (py | sy[q]) & (pz | sz[q]) &
                                 uint32_t(within_surface || surf[q] != ps);  // (separate surfaces only, by default)
                    for (uint32_t q = from; q < end; ++q) {
                        near[m] = q;
                        m += hit[q];
                    }
                }
                const Item& a = items[p];
                for (uint32_t e = 0; e < m; ++e) {
                    const Item& b = items[near[e]];
                    if (shares_vertex(a.v, b.v)) continue;
                    const uint32_t i = std::min(a.tri, b.tri), j = std::max(a.tri, b.tri);
                    IntersectionSeg s;
                    if (!cross_pair(tri_with_normal(scene, i, normal[i]), tri_with_normal(scene, j, normal[j]), tol, sine2, s.A, s.B)) continue;
                    s.tri[0] = i;
                    s.tri[1] = j;
                    out.push_back(s);
                }
            }
        }
        found[chunk] = std::move(out);
    });
    // Concatenated and sorted by pair: every pair is found once.
    std::vector<IntersectionSeg> segs;
    for (const auto& f : found) segs.insert(segs.end(), f.begin(), f.end());
    std::sort(segs.begin(), segs.end(), [](const IntersectionSeg& a, const IntersectionSeg& b) {
        return a.tri[0] != b.tri[0] ? a.tri[0] < b.tri[0] : a.tri[1] < b.tri[1];
    });
    return segs;
}

std::vector<Polyline3> chain_segments(const std::vector<IntersectionSeg>& segs) {
    // Nodes: the distinct endpoints, numbered in lexicographic order.
    const size_t n = segs.size();
    auto end_point = [&](size_t e) { return e % 2 ? segs[e / 2].B : segs[e / 2].A; };
    std::vector<uint32_t> order(2 * n);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const dvec3 pa = end_point(a), pb = end_point(b);
        return lex_less(pa, pb) || (pa == pb && a < b);
    });
    std::vector<uint32_t> node(2 * n), node_start;  // node of each end; node k's ends: order[node_start[k] ..
    for (size_t r = 0; r < order.size(); ++r) {
        if (r == 0 || end_point(order[r]) != end_point(order[r - 1])) node_start.push_back(uint32_t(r));
        node[order[r]] = uint32_t(node_start.size() - 1);
    }
    node_start.push_back(uint32_t(order.size()));
    auto degree = [&](uint32_t k) { return node_start[k + 1] - node_start[k]; };
    std::vector<char> used(n, 0);
    std::vector<Polyline3> out;
    // Walks from end e's node along its segment until a node of degree != 2.
    auto walk = [&](uint32_t e) {
        Polyline3 line;
        const uint32_t first = node[e];
        line.points.push_back(end_point(e));
        for (;;) {
            used[e / 2] = 1;
            const uint32_t far = e ^ 1u, k = node[far];
            line.points.push_back(end_point(far));
            if (k == first) {
                line.closed = true;
                break;
            }
            if (degree(k) != 2) break;
            const uint32_t a = order[node_start[k]], b = order[node_start[k] + 1];
            e = a == far ? b : a;
            if (used[e / 2]) break;
        }
        out.push_back(std::move(line));
    };
    for (uint32_t k = 0; k + 1 < node_start.size(); ++k)
        if (degree(k) != 2)
            for (uint32_t r = node_start[k]; r < node_start[k + 1]; ++r)
                if (!used[order[r] / 2]) walk(order[r]);
    for (uint32_t s = 0; s < n; ++s)
        if (!used[s]) walk(2 * s);
    return out;
}

}  // namespace lw
