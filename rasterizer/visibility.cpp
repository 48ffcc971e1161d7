// Stage 6: visibility (CONVENTIONS.md section 5) by the ray-triangle test
// of the notes, problem 4.
#include <cmath>

#include <glm/geometric.hpp>

#include "parallel.hpp"
#include "stages.hpp"

namespace lw {

dvec3 triangle_normal(dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    const dvec3 v2 = glm::normalize(Q2 - Q1);  // v2 = (Q2 - Q1)/|Q2 - Q1|
    const dvec3 v3 = glm::normalize(Q3 - Q1);  // v3 = (Q3 - Q1)/|Q3 - Q1|
    return glm::cross(v2, v3);                 // n = v2 x v3 (may face either way)
}

RayHit ray_triangle(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    return ray_triangle_within(R, d, Q1, Q2, Q3, triangle_normal(Q1, Q2, Q3), -HUGE_VAL, HUGE_VAL);
}

RayHit ray_triangle_within(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3, dvec3 n, double lo, double hi) {
    RayHit out;
    if (!plane_lambda(R, d, Q1, n, out.lambda)) return out;  // lambda = Delta/delta (none: parallel)
    if (!(out.lambda > lo && out.lambda < hi)) return out;  // plane met outside the range asked about
    const dvec3 Q = R + out.lambda * d;              // Q = R + (Delta/delta) d
    const dvec3 v2 = glm::normalize(Q2 - Q1), v3 = glm::normalize(Q3 - Q1);
    // alpha3 = h/H: heights off Q1Q2 of Q and of Q3 (signed along n).
    const double h3 = glm::dot(glm::cross(v2, Q - Q1), n), H3 = glm::dot(glm::cross(v2, Q3 - Q1), n);
    // alpha2: the same with the roles of Q2 and Q3 reversed.
    const double h2 = glm::dot(glm::cross(v3, Q - Q1), n), H2 = glm::dot(glm::cross(v3, Q2 - Q1), n);
    out.alpha3 = h3 / H3;
    out.alpha2 = h2 / H2;
    out.alpha1 = 1.0 - out.alpha2 - out.alpha3;      // alpha1 = 1 - alpha2 - alpha3
    constexpr double kEdge = -1e-12;                 // a ray through a shared side hits both
    out.hit = out.alpha1 >= kEdge && out.alpha2 >= kEdge && out.alpha3 >= kEdge;
    return out;
}

}  // namespace lw

#include <algorithm>
#include <cmath>

namespace lw {
namespace {

// Cell size for n items spread over the image: a few items per cell.
double cell_size_for(const Camera& cam, size_t n) {
    const double area = double(cam.width) * cam.height;
    return std::clamp(std::sqrt(area / double(std::max<size_t>(n, 1))) * 3.0, 2.0, 64.0);
}

}  // namespace

Occluders build_occluders(const Scene& scene, const Camera& cam, double diagonal, bool brute, int threads,
                          size_t drawn) {
    Occluders occ;
    occ.scene = &scene;
    occ.cam = cam;
    occ.near_touch = 1e-5 * diagonal;
    occ.brute = brute;
    const double s_eps = 1e-9 * std::max(diagonal, 1e-300);
    // Every vertex's view distance s and pixel, once.
    const size_t nv = scene.positions.size(), nt = scene.triangles.size();
    std::vector<double> s(nv);
    std::vector<dvec2> px(nv);
    parallel_chunks(nv, threads, 1 << 15, [&](int, size_t, size_t lo, size_t hi) {
        for (size_t v = lo; v < hi; ++v) {
            s[v] = view_distance(cam.frame, scene.positions[v]);
            px[v] = s[v] > s_eps || cam.orthographic ? to_pixel(cam, scene.positions[v]) : dvec2(0.0);
        }
    });
    // Each triangle that may hide something, with its image's bounding box:
    // counted per chunk first, then written in place at the chunk's offset.
    enum Role : uint8_t { kNone, kItem, kGlobal };
    auto role = [&](const Triangle& T) {
        const double s0 = s[T.v[0]], s1 = s[T.v[1]], s2 = s[T.v[2]];
        if (s0 <= 0 && s1 <= 0 && s2 <= 0) return kNone;  // wholly behind: hides nothing
        if (!cam.orthographic && (s0 <= s_eps || s1 <= s_eps || s2 <= s_eps)) return kGlobal;  // unbounded image
        const dvec2 a = glm::min(px[T.v[0]], glm::min(px[T.v[1]], px[T.v[2]]));
        const dvec2 b = glm::max(px[T.v[0]], glm::max(px[T.v[1]], px[T.v[2]]));
        return b.x < 0 || b.y < 0 || a.x > cam.width || a.y > cam.height ? kNone : kItem;  // off the image: none
    };
    constexpr size_t kChunk = 1 << 15;
    const size_t chunks = (nt + kChunk - 1) / kChunk;
    std::vector<size_t> n_items(chunks + 1, 0), n_global(chunks + 1, 0);
    std::vector<Role> roles(nt);
    parallel_chunks(nt, threads, kChunk, [&](int, size_t c, size_t lo, size_t hi) {
        size_t items = 0, global = 0;  // (counted here: chunks' counters side by side share a cache line)
        for (size_t t = lo; t < hi; ++t) {
            const Role r = roles[t] = role(scene.triangles[t]);
            items += r == kItem;
            global += r == kGlobal;
        }
        n_items[c + 1] = items;
        n_global[c + 1] = global;
    });
    for (size_t c = 0; c < chunks; ++c) {
        n_items[c + 1] += n_items[c];
        n_global[c + 1] += n_global[c];
    }
    occ.items.resize(n_items[chunks]);
    occ.global.resize(n_global[chunks]);
    auto s_lo_of = [&](const Triangle& T) { return float_below(std::min(std::min(s[T.v[0]], s[T.v[1]]), s[T.v[2]])); };
    // The compact boxes pay for their memory when many drawn edges will ask
    // (as for the world grid below). So do items ranked nearest first (by
    // s_lo, then triangle): every cell list then comes out in that order,
    // and a ray stops at the first item that starts beyond its point.
    // by_rank[r] is the triangle of the r-th item.
    const bool many_queries = drawn * 16 > occ.item_count();
    std::vector<uint64_t> by_rank;
    if (many_queries) {
        by_rank.resize(occ.items.size());
        parallel_chunks(nt, threads, kChunk, [&](int, size_t c, size_t lo, size_t hi) {
            size_t ni = n_items[c];
            for (size_t t = lo; t < hi; ++t)
                if (roles[t] == kItem) by_rank[ni++] = (uint64_t(float_order(s_lo_of(scene.triangles[t]))) << 32) | t;
        });
        sort_indexed_keys(by_rank);
        occ.depth_ranked = true;
    }
    // Triangle t as an occluder (an item with its image, or a global one).
    auto make_item = [&](size_t t, Role r) {
        const Triangle& T = scene.triangles[t];
        const dvec3 Q1 = scene.positions[T.v[0]];
        OccItem item{Q1, triangle_normal(Q1, scene.positions[T.v[1]], scene.positions[T.v[2]]), s_lo_of(T),
                     float_above(std::max(std::max(s[T.v[0]], s[T.v[1]]), s[T.v[2]])), uint32_t(t)};
        if (r == kGlobal) return item;
        const dvec2 a = glm::min(px[T.v[0]], glm::min(px[T.v[1]], px[T.v[2]]));
        const dvec2 b = glm::max(px[T.v[0]], glm::max(px[T.v[1]], px[T.v[2]]));
        item.x_lo = float_below(a.x);  // image box, rounded outwards
        item.y_lo = float_below(a.y);
        item.x_hi = float_above(b.x);
        item.y_hi = float_above(b.y);
        const dvec2 far = glm::max(glm::abs(a), glm::abs(b));
        if (far.x < 1e5 && far.y < 1e5) {
            for (int k = 0; k < 3; ++k) {
                item.px[k] = float(px[T.v[k]].x);
                item.py[k] = float(px[T.v[k]].y);
                const double len = glm::length(px[T.v[(k + 1) % 3]] - px[T.v[k]]);
                item.inv_len[k] = len > 1e-6 ? float(1.0 / len) : 0.0f;
            }
            item.has_image = true;
        }
        return item;
    };
    // Written in order, place after place (ranked: each item's triangle
    // read from where it is, rather than each item stored far from the last).
    parallel_chunks(nt, threads, kChunk, [&](int, size_t c, size_t lo, size_t hi) {
        size_t ni = n_items[c], ng = n_global[c];
        for (size_t t = lo; t < hi; ++t) {
            const Role r = roles[t];
            if (r == kGlobal) occ.global[ng++] = make_item(t, r);
            else if (r == kItem && !many_queries) occ.items[ni++] = make_item(t, r);
        }
    });
    if (many_queries) {
        occ.boxes.resize(occ.item_count());
        parallel_chunks(occ.items.size(), threads, kChunk, [&](int, size_t, size_t lo, size_t hi) {
            for (size_t i = lo; i < hi; ++i) {
                const OccItem& it = occ.items[i] = make_item(uint32_t(by_rank[i]), kItem);
                occ.boxes[i] = {it.s_lo, it.s_hi, it.x_lo, it.y_lo, it.x_hi, it.y_hi};
            }
        });
        for (size_t g = 0; g < occ.global.size(); ++g) {
            const OccItem& it = occ.global[g];
            occ.boxes[occ.items.size() + g] = {it.s_lo, it.s_hi, it.x_lo, it.y_lo, it.x_hi, it.y_hi};
        }
    }
    if (brute) return occ;
    // Image cells for the rays (and pierce tests), world cells for pierce tests.
    occ.grid = ImageGrid(cam.width, cam.height, cell_size_for(cam, occ.items.size()));
    auto image_cells = [&](size_t i, auto emit) {
        const OccItem& it = occ.items[i];
        if (!it.has_image) return occ.grid.for_box(dvec2(it.x_lo, it.y_lo), dvec2(it.x_hi, it.y_hi), emit);
        // A box in one cell: the triangle is in it too.
        if (occ.grid.col(it.x_lo) == occ.grid.col(it.x_hi) && occ.grid.row(it.y_lo) == occ.grid.row(it.y_hi))
            return emit(size_t(occ.grid.row(it.y_lo)) * size_t(occ.grid.nx) + size_t(occ.grid.col(it.x_lo)));
        // Only the cells the image triangle itself touches, not all of its box.
        const Triangle& T = scene.triangles[it.tri];
        const dvec2 a = px[T.v[0]], b = px[T.v[1]], c = px[T.v[2]];
        const double orient = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) >= 0 ? 1.0 : -1.0;
        const dvec2 corner[3] = {a, b, c};
        dvec2 e[3];
        double slack[3];
        for (int k = 0; k < 3; ++k) {
            e[k] = orient * (corner[(k + 1) % 3] - corner[k]);
            slack[k] = -1e-6 * (std::abs(e[k].x) + std::abs(e[k].y));
        }
        // The cells of its box, row by row (as ImageGrid::for_box has them).
        const double h = occ.grid.cell;
        const int i0 = occ.grid.col(it.x_lo), i1 = occ.grid.col(it.x_hi), j0 = occ.grid.row(it.y_lo), j1 = occ.grid.row(it.y_hi);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const double x0 = double(i) * h, y0 = double(j) * h;
                bool touches = true;
                for (int k = 0; k < 3 && touches; ++k) {
                    // The cell corner farthest inside this side; the cell misses if even it is outside.
                    const double fx = e[k].y < 0 ? x0 + h : x0, fy = e[k].x > 0 ? y0 + h : y0;
                    touches = !(e[k].x * (fy - corner[k].y) - e[k].y * (fx - corner[k].x) < slack[k]);
                }
                if (touches) emit(size_t(j) * size_t(occ.grid.nx) + size_t(i));
            }
    };
    // With many queries to come, each triangle's cells are found once (and
    // kept meanwhile); with few, found twice (no memory for them).
    // (Ranked nearest first, the first items have the biggest images: many
    // ranges even the workers' shares out.)
    if (many_queries) occ.cells.build_once(occ.grid.cells(), occ.items.size(), image_cells, threads, 4);
    else occ.cells.build(occ.grid.cells(), occ.items.size(), image_cells, threads);
    // A world grid pays for itself when many drawn edges ask it for pierce
    // candidates (a CAD model); with few (a smooth mesh's silhouette), the
    // image grid's lists along each edge are cheaper than building it. Either
    // way every triangle an edge pierces is among the candidates.
    occ.has_space = many_queries;
    if (!occ.has_space) return occ;
    const Bounds box = scene_bounds(scene);
    const dvec3 pad(1e-9 * diagonal);
    occ.space = Grid3(box.lo - pad, box.hi + pad, occ.item_count(), 2.0);
    occ.space.cells.build_once(occ.space.cell_count(), occ.item_count(), [&](size_t i, auto emit) {
        const Triangle& T = scene.triangles[occ.item(uint32_t(i)).tri];
        const dvec3 p = scene.positions[T.v[0]], q = scene.positions[T.v[1]], r = scene.positions[T.v[2]];
        occ.space.for_box(glm::min(p, glm::min(q, r)) - pad, glm::max(p, glm::max(q, r)) + pad, emit);
    }, threads);
    return occ;
}

namespace {

// Does the occluder meet the open segment R -> R + d (P = R + d at view
// distance sP), away from P? (conv. 5)
// `lambda` is where along it (0 at R, 1 at P).
bool hides(const Occluders& occ, const OccItem& it, dvec3 R, dvec3 d, double sP, double& lambda) {
    if (it.s_lo >= sP) return false;  // wholly beyond P: cannot be met before it
    const Scene& sc = *occ.scene;
    const Triangle& T = sc.triangles[it.tri];
    constexpr double kEnd = 1e-9;  // met within a relative 1e-9 of either end: no
    const RayHit h = ray_triangle_within(R, d, it.Q1, sc.positions[T.v[1]], sc.positions[T.v[2]], it.n, kEnd,
                                         1.0 - kEnd);
    lambda = h.lambda;
    return h.hit && (1.0 - h.lambda) * glm::length(d) > occ.near_touch;  // met at P itself: no
}

// Calls stop(item, lambda) for each occluder that hides P (conv. 5), each once, in
// a fixed order, until stop returns true; returns whether it did. A `hint`
// (an item that hid a point before) is tried first, for any-hit queries only
// (it may be met again later).
template <class Stop>
bool each_hider(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident,
                const uint32_t* hint, Stop&& stop) {
    const Frame& f = occ.cam.frame;
    // The segment from the eye to P (orthographic: from P's foot on s = 0).
    const double sP = view_distance(f, P);
    const dvec3 R = occ.cam.orthographic ? P - sP * f.t_hat : f.C;
    const dvec3 d = P - R;
    auto test = [&](uint32_t i) {
        const OccBox b = occ.box(i);
        if (b.box_misses(px, px)) return false;  // its image's box does not cover P's pixel
        if (b.s_lo >= sP) return false;          // wholly beyond P: cannot be met before it
        const OccItem& it = occ.item(i);
        if (it.image_misses(px)) return false;    // its image does not cover P's pixel
        if (std::find(incident, incident + n_incident, it.tri) != incident + n_incident) return false;
        double lambda = 0.0;
        return hides(occ, it, R, d, sP, lambda) && stop(i, lambda);
    };
    const uint32_t n_items = uint32_t(occ.items.size()), n_all = uint32_t(occ.item_count());
    if (hint && *hint < n_all && test(*hint)) return true;  // the last hider first
    for (uint32_t i = n_items; i < n_all; ++i)
        if (test(i)) return true;
    if (occ.brute) {
        for (uint32_t i = 0; i < n_items; ++i)
            if (test(i)) return true;
        return false;
    }
    // An item is listed once per cell, and items and global are disjoint.
    const size_t c = occ.grid.cell_of(px);
    for (const uint32_t* it = occ.cells.begin(c); it != occ.cells.end(c); ++it) {
        if (occ.depth_ranked && occ.box(*it).s_lo >= sP) break;  // nearest first: the rest are beyond P too
        if (test(*it)) return true;
    }
    return false;
}

}  // namespace

bool is_hidden(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident) {
    return each_hider(occ, P, px, incident, n_incident, nullptr, [](uint32_t, double) { return true; });  // any hit: stop at the first
}

bool is_hidden(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident,
               uint32_t& hint) {
    return each_hider(occ, P, px, incident, n_incident, &hint, [&](uint32_t i, double) {
        hint = i;
        return true;
    });
}

int occlusion_level(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident,
                    int max_level) {
    // Every hider, then sorted along the segment from the eye to P.
    struct Hit {
        double lambda;
        uint32_t tri;
    };
    std::vector<Hit> hits;
    each_hider(occ, P, px, incident, n_incident, nullptr, [&](uint32_t i, double lambda) {
        hits.push_back({lambda, occ.item(i).tri});
        return false;  // all of them
    });
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
        return a.lambda != b.lambda ? a.lambda < b.lambda : a.tri < b.tri;
    });
    // A surface a hit, but triangles sharing a vertex met at one point (the
    // segment through their common side or corner) are one surface.
    const Scene& sc = *occ.scene;
    const Frame& f = occ.cam.frame;
    const double length = occ.cam.orthographic ? view_distance(f, P) : glm::length(P - f.C);
    auto share_vertex = [&](uint32_t a, uint32_t b) {
        const Triangle &A = sc.triangles[a], &B = sc.triangles[b];
        for (uint32_t u : A.v)
            if (std::find(std::begin(B.v), std::end(B.v), u) != std::end(B.v)) return true;
        return false;
    };
    int level = 0;
    size_t start = 0;  // the first hit of the current surface
    for (size_t k = 0; k < hits.size() && level <= max_level; ++k) {
        if (k > 0 && (hits[k].lambda - hits[start].lambda) * length <= occ.near_touch &&
            share_vertex(hits[k].tri, hits[k - 1].tri))
            continue;  // the same surface
        ++level;
        start = k;
    }
    return std::min(level, max_level + 1);
}

}  // namespace lw
