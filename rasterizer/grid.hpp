// Flat cell lists (CSR): for every cell, the items that touch it. Built in
// two passes over the items (count, then fill), so there is no per-cell
// allocation; item order within a cell is ascending, which keeps every
// query deterministic.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace lw {

struct CellLists {
    std::vector<uint32_t> start;  // cell c holds items[start[c] .. start[c+1])
    std::vector<uint32_t> items;

    // cells_of(item, emit) calls emit(cell) for each cell the item touches.
    template <class CellsOf>
    void build(size_t cell_count, size_t item_count, CellsOf&& cells_of) {
        start.assign(cell_count + 1, 0);
        for (size_t i = 0; i < item_count; ++i)
            cells_of(i, [&](size_t c) { ++start[c + 1]; });
        for (size_t c = 0; c < cell_count; ++c) start[c + 1] += start[c];
        items.resize(start[cell_count]);
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (size_t i = 0; i < item_count; ++i)
            cells_of(i, [&](size_t c) { items[fill[c]++] = static_cast<uint32_t>(i); });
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

#include <cmath>

#include <glm/vec2.hpp>

namespace lw {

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
    int col(double x) const { return std::clamp(int(std::floor(x / cell)), 0, nx - 1); }
    int row(double y) const { return std::clamp(int(std::floor(y / cell)), 0, ny - 1); }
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
