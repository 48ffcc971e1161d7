// Hand-built scenes for the tests: boxes as welded mesh instances.
#pragma once

#include <random>

#include "linework/linework.hpp"

namespace lwtest {

// Appends an axis-aligned box [lo, hi] as one mesh instance (8 vertices,
// 12 triangles). `flip` reverses the winding of every other triangle, to
// show that nothing depends on it.
inline void add_box(lw::Scene& s, lw::dvec3 lo, lw::dvec3 hi, bool flip = false) {
    lw::Instance inst;
    inst.node = uint32_t(s.instances.size());
    inst.first_vertex = uint32_t(s.positions.size());
    inst.vertex_count = 8;
    inst.first_triangle = uint32_t(s.triangles.size());
    inst.triangle_count = 12;
    for (int i = 0; i < 8; ++i)
        s.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    // Faces as quads of corner numbers (bit 0 = x, bit 1 = y, bit 2 = z).
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const uint32_t b = inst.first_vertex, id = uint32_t(s.instances.size());
    int n = 0;
    for (const auto& q : quads) {
        for (int half = 0; half < 2; ++half, ++n) {
            uint32_t t[3] = {b + uint32_t(q[0]), b + uint32_t(q[half ? 2 : 1]), b + uint32_t(q[half ? 3 : 2])};
            if (flip && n % 2) std::swap(t[1], t[2]);
            s.triangles.push_back({{t[0], t[1], t[2]}, id});
        }
    }
    s.instances.push_back(inst);
}

inline lw::Camera look(lw::dvec3 eye, lw::dvec3 target, int w = 800, int h = 600, double fov = 45.0,
                       bool left = false, lw::dvec3 up = {0, 1, 0}) {
    return lw::make_camera(lw::make_frame(eye, target - eye, up, left), false, fov, 1.0, 1e-3, w, h);
}

// A random field of boxes, some overlapping, some interpenetrating.
inline lw::Scene random_boxes(unsigned seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-3.0, 3.0), size(0.2, 1.5);
    lw::Scene s;
    for (int i = 0; i < count; ++i) {
        const lw::dvec3 lo{pos(rng), pos(rng) * 0.5, pos(rng)};
        add_box(s, lo, lo + lw::dvec3(size(rng), size(rng), size(rng)), i % 3 == 0);
    }
    return s;
}

}  // namespace lwtest
