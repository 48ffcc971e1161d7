// Flat cell lists (CSR): for every cell, the items that touch it. Built in
// two passes over the items (count, then fill), so there is no per-cell
// allocation; item order within a cell is ascending, which keeps every
// query deterministic.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "parallel.hpp"

namespace lw {

// An unsigned key that sorts as the float x does (negative ones reversed),
// for sorting by a float with integer sorts and ties broken by an index.
inline uint32_t float_order(float x) {
    uint32_t b;
    std::memcpy(&b, &x, 4);
    return (b & 0x80000000u) ? ~b : (b | 0x80000000u);
}

// Sorts keys (high word: what to sort by, low word: their index, ascending
// as given) into ascending order, as std::sort would: a stable radix sort
// of the high words, three passes of 11 bits (the low words then stay in
// order among equal high words).
inline void sort_indexed_keys(std::vector<uint64_t>& keys) {
    std::vector<uint64_t> other(keys.size());
    for (int shift = 32; shift < 64; shift += 11) {
        std::vector<uint32_t> count(2048 + 1, 0);
        for (uint64_t k : keys) ++count[((k >> shift) & 2047) + 1];
        for (size_t b = 1; b <= 2048; ++b) count[b] += count[b - 1];
        for (uint64_t k : keys) other[count[(k >> shift) & 2047]++] = k;
        keys.swap(other);
    }
}

// The two-pass fill's middle step: per-range counts (count[w][c], items of
// range w in cell c) become write offsets, count[w][c] where range w starts
// writing in cell c (the ranges in order, so the lists come out as one pass
// over the items would make them), and start[c] where cell c starts
// (start[cell_count] the total, which is returned).
inline uint32_t offsets_from_counts(std::vector<std::vector<uint32_t>>& count, std::vector<uint32_t>& start,
                                    size_t cell_count) {
    start.assign(cell_count + 1, 0);
    uint32_t total = 0;
    for (size_t c = 0; c < cell_count; ++c) {
        start[c] = total;
        for (std::vector<uint32_t>& range : count) {
            const uint32_t n = range[c];
            range[c] = total;
            total += n;
        }
    }
    start[cell_count] = total;
    return total;
}

struct CellLists {
    std::vector<uint32_t> start;  // cell c holds items[start[c] .. start[c+1])
    std::vector<uint32_t> items;

    // cells_of(item, emit) calls emit(cell) for each cell the item touches.
    // The items are cut into contiguous ranges (ranges_per_worker a worker,
    // more when items cost unevenly: depth-ranked ones, say), taken by the
    // workers as they come free; each range counts and fills at offsets
    // fixed by the ranges before it: the same lists as one thread makes.
    template <class CellsOf>
    void build(size_t cell_count, size_t item_count, CellsOf&& cells_of, int threads = 1, int ranges_per_worker = 1) {
        const size_t ranges = range_count(item_count, threads, ranges_per_worker);
        const size_t range = std::max<size_t>((item_count + ranges - 1) / ranges, 1);
        std::vector<std::vector<uint32_t>> count(ranges, std::vector<uint32_t>(cell_count, 0));
        parallel_chunks(item_count, threads, range, [&](int, size_t w, size_t lo, size_t hi) {
            for (size_t i = lo; i < hi; ++i) cells_of(i, [&](size_t c) { ++count[w][c]; });
        });
        items.resize(offsets_from_counts(count, start, cell_count));
        parallel_chunks(item_count, threads, range, [&](int, size_t w, size_t lo, size_t hi) {
            for (size_t i = lo; i < hi; ++i) cells_of(i, [&](size_t c) { items[count[w][c]++] = static_cast<uint32_t>(i); });
        });
    }
    // The same lists, calling a costly cells_of only once an item: the
    // counting pass records each range's cells in order, the filling pass
    // replays them (4 bytes a cell an item of scratch).
    template <class CellsOf>
    void build_once(size_t cell_count, size_t item_count, CellsOf&& cells_of, int threads = 1, int ranges_per_worker = 1) {
        const size_t ranges = range_count(item_count, threads, ranges_per_worker);
        const size_t range = std::max<size_t>((item_count + ranges - 1) / ranges, 1);
        std::vector<std::vector<uint32_t>> count(ranges, std::vector<uint32_t>(cell_count, 0));
        std::vector<std::vector<uint32_t>> seq(ranges);  // range w's cells, item after item
        std::vector<uint32_t> item_end(item_count);     // where item i's cells end in its range's seq
        parallel_chunks(item_count, threads, range, [&](int, size_t w, size_t lo, size_t hi) {
            std::vector<uint32_t> cells;  // (a vector of this worker's own while it grows)
            uint32_t* n = count[w].data();
            for (size_t i = lo; i < hi; ++i) {
                cells_of(i, [&](size_t c) {
                    ++n[c];
                    cells.push_back(uint32_t(c));
                });
                item_end[i] = uint32_t(cells.size());
            }
            seq[w] = std::move(cells);
        });
        items.resize(offsets_from_counts(count, start, cell_count));
        parallel_chunks(item_count, threads, range, [&](int, size_t w, size_t lo, size_t hi) {
            uint32_t k = 0;
            for (size_t i = lo; i < hi; ++i)
                for (; k < item_end[i]; ++k) items[count[w][seq[w][k]]++] = static_cast<uint32_t>(i);
        });
    }
    // Ranges of at least 8192 items, ranges_per_worker a worker at most.
    static size_t range_count(size_t item_count, int threads, int ranges_per_worker) {
        return std::clamp<size_t>(item_count / 8192, 1, size_t(worker_count(threads)) * size_t(std::max(ranges_per_worker, 1)));
    }
    const uint32_t* begin(size_t c) const { return items.data() + start[c]; }
    const uint32_t* end(size_t c) const { return items.data() + start[c + 1]; }
};

// Marks items seen during one query, so a query visits each item once.
// Stamps are reset by bumping the query number, not by clearing.
struct SeenStamps {
    std::vector<uint32_t> stamp;
    uint32_t now = 0;
    void reset(size_t n) { stamp.assign(n, 0); now = 0; }
    void next_query() {
        if (++now == 0) { std::fill(stamp.begin(), stamp.end(), 0); now = 1; }
    }
    bool first_visit(uint32_t item) {
        if (stamp[item] == now) return false;
        stamp[item] = now;
        return true;
    }
};

}  // namespace lw

#include <climits>
#include <cmath>

#include <glm/vec2.hpp>

namespace lw {

// int(std::floor(v)) without the floor: truncate, then step down below
// zero (the same for every v, out-of-range ones included, on x86-64).
inline int floor_int(double v) {
    const int i = int(v);
    return i - (v < double(i) && i != INT_MIN);
}

// A uniform grid of square cells over the image [0, W] x [0, H].
struct ImageGrid {
    double cell = 8.0;  // pixels
    int nx = 1, ny = 1;

    ImageGrid() = default;
    ImageGrid(int width, int height, double cell_px)
        : cell(cell_px),
          nx(std::max(1, int(std::ceil(width / cell_px)))),
          ny(std::max(1, int(std::ceil(height / cell_px)))) {}

    size_t cells() const { return size_t(nx) * ny; }
    int col(double x) const { return std::clamp(floor_int(x / cell), 0, nx - 1); }
    int row(double y) const { return std::clamp(floor_int(y / cell), 0, ny - 1); }
    size_t cell_of(glm::dvec2 p) const { return size_t(row(p.y)) * nx + col(p.x); }

    // Every cell the box [lo, hi] touches.
    template <class F>
    void for_box(glm::dvec2 lo, glm::dvec2 hi, F&& f) const {
        const int i0 = col(lo.x), i1 = col(hi.x), j0 = row(lo.y), j1 = row(hi.y);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) f(size_t(j) * nx + i);
    }

    // Every cell the segment p-q touches (row by row, padded a hair so that
    // a point on a cell border is found from both sides).
    template <class F>
    void for_segment(glm::dvec2 p, glm::dvec2 q, F&& f) const {
        constexpr double pad = 1e-7;
        const double ylo = std::min(p.y, q.y) - pad, yhi = std::max(p.y, q.y) + pad;
        const int j0 = row(ylo), j1 = row(yhi);
        const double dy = q.y - p.y, dx = q.x - p.x;
        for (int j = j0; j <= j1; ++j) {
            const double a = std::max(ylo, j * cell), b = std::min(yhi, (j + 1) * cell);
            double xa, xb;
            if (std::abs(dy) < 1e-12) {
                xa = std::min(p.x, q.x);
                xb = std::max(p.x, q.x);
            } else {
                const double ta = std::clamp((a - p.y) / dy, 0.0, 1.0), tb = std::clamp((b - p.y) / dy, 0.0, 1.0);
                xa = p.x + dx * ta;
                xb = p.x + dx * tb;
                if (xa > xb) std::swap(xa, xb);
            }
            const int i0 = col(xa - pad), i1 = col(xb + pad);
            for (int i = i0; i <= i1; ++i) f(size_t(j) * nx + i);
        }
    }
};

}  // namespace lw

#include <glm/vec3.hpp>

namespace lw {

// A uniform grid of cubic cells over a box of world space.
struct Grid3 {
    glm::dvec3 lo{0.0};
    double h = 1.0;  // cell side
    int n[3] = {1, 1, 1};
    CellLists cells;

    Grid3() = default;
    // About `cells_per_item` cells an item over the box [lo, hi].
    Grid3(glm::dvec3 box_lo, glm::dvec3 box_hi, size_t items, double cells_per_item) : lo(box_lo) {
        const glm::dvec3 ext = box_hi - box_lo;
        const double longest = std::max({ext.x, ext.y, ext.z, 1e-300});
        const double volume = std::max(ext.x, longest * 1e-3) * std::max(ext.y, longest * 1e-3) *
                              std::max(ext.z, longest * 1e-3);
        h = std::max(std::cbrt(volume / std::max(1.0, double(items) * cells_per_item)), longest / 1024.0);
        for (int k = 0; k < 3; ++k) n[k] = std::clamp(int(std::ceil(ext[k] / h)), 1, 1024);
    }
    size_t cell_count() const { return size_t(n[0]) * n[1] * n[2]; }
    int index(double x, int k) const { return std::clamp(floor_int((x - lo[k]) / h), 0, n[k] - 1); }
    size_t cell(int x, int y, int z) const { return (size_t(z) * n[1] + y) * n[0] + x; }

    // Every cell the box [a, b] touches.
    template <class F>
    void for_box(glm::dvec3 a, glm::dvec3 b, F&& f) const {
        const int x0 = index(a.x, 0), x1 = index(b.x, 0), y0 = index(a.y, 1), y1 = index(b.y, 1);
        const int z0 = index(a.z, 2), z1 = index(b.z, 2);
        for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) f(cell(x, y, z));
    }

    // Every cell the segment A-B passes through (a 3-D DDA walk; points
    // outside the grid count as in its border cells, as for_box has them).
    template <class F>
    void for_segment(glm::dvec3 A, glm::dvec3 B, F&& f) const {
        const glm::dvec3 d = B - A;
        int i[3], step[3], last[3];
        double t_max[3], t_delta[3];
        for (int k = 0; k < 3; ++k) {
            i[k] = index(A[k], k);
            last[k] = index(B[k], k);
            step[k] = last[k] > i[k] ? 1 : last[k] < i[k] ? -1 : 0;
            if (step[k] == 0) {
                t_max[k] = t_delta[k] = HUGE_VAL;
                continue;
            }
            const double boundary = lo[k] + (i[k] + (step[k] > 0 ? 1 : 0)) * h;
            t_max[k] = (boundary - A[k]) / d[k];
            t_delta[k] = h / std::abs(d[k]);
        }
        for (;;) {
            f(cell(i[0], i[1], i[2]));
            if (i[0] == last[0] && i[1] == last[1] && i[2] == last[2]) return;
            int k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
            if (i[k] == last[k]) {  // rounding: that axis is done; take the next one that is not
                t_max[k] = HUGE_VAL;
                k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
                if (t_max[k] == HUGE_VAL) return;
            }
            i[k] += step[k];
            t_max[k] += t_delta[k];
        }
    }
};

}  // namespace lw

