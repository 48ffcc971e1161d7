// Intersection lines (issue 6) on scenes whose answer is known in closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include <glm/geometric.hpp>

#include "grid.hpp"
#include "intersect.hpp"
#include "scenes.hpp"

using lw::dvec3;

namespace {

using lwtest::add_cylinder;
using lwtest::add_mesh;
using lwtest::add_plane;
using lwtest::add_tube_wall;

// A pipe: outer and inner walls joined by annular end caps.
void add_pipe(lw::Scene& s, double R, double r, double y0, double y1, int n) {
    std::vector<dvec3> pts;
    std::vector<std::array<uint32_t, 3>> tris;
    add_tube_wall(pts, tris, 0, 0, R, y0, y1, n, 0.1);
    add_tube_wall(pts, tris, 0, 0, r, y0, y1, n, 0.1);
    const uint32_t in = 2 * uint32_t(n);
    for (uint32_t i = 0; i < uint32_t(n); ++i) {
        const uint32_t j = (i + 1) % uint32_t(n);
        for (uint32_t e = 0; e < 2; ++e) {  // e = 0: bottom ring, 1: top ring
            tris.push_back({2 * i + e, 2 * j + e, in + 2 * j + e});
            tris.push_back({2 * i + e, in + 2 * j + e, in + 2 * i + e});
        }
    }
    add_mesh(s, pts, tris);
}

double tol_of(const lw::Scene& s) { return 1e-5 * lw::scene_bounds(s).diagonal(); }

double total_length(const std::vector<lw::IntersectionSeg>& segs) {
    double L = 0;
    for (const auto& g : segs) L += glm::length(g.B - g.A);
    return L;
}

// The perimeter of a regular n-gon of circumradius r.
double ngon_perimeter(int n, double r) { return 2 * n * r * std::sin(M_PI / n); }

// Distance from (x, z) to the boundary of the n-gon (radius r, phase) around the origin.
double ngon_distance(double x, double z, int n, double r, double phase) {
    double best = HUGE_VAL;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n + phase, b = 2 * M_PI * (i + 1) / n + phase;
        const glm::dvec2 p{x, z}, u{r * std::cos(a), r * std::sin(a)}, v{r * std::cos(b), r * std::sin(b)};
        const double t = std::clamp(glm::dot(p - u, v - u) / glm::dot(v - u, v - u), 0.0, 1.0);
        best = std::min(best, glm::length(p - (u + t * (v - u))));
    }
    return best;
}

bool has_endpoint(const std::vector<lw::IntersectionSeg>& segs, dvec3 P, double eps = 1e-12) {
    for (const auto& g : segs)
        if (glm::length(g.A - P) < eps || glm::length(g.B - P) < eps) return true;
    return false;
}

// The radix sort both the intersection sweep and the occluders' depth
// ranking use: what std::sort gives, for floats of either sign, ties,
// zeros of both signs and infinities.
TEST(Intersect, IndexedKeysSortAsStdSortDoes) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1e3f, 1e3f);
    const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, INFINITY, -INFINITY, 1e-40f, -1e-40f};
    for (size_t n : {0u, 1u, 2u, 17u, 5000u, 70000u}) {
        std::vector<uint64_t> keys(n);
        for (uint32_t i = 0; i < n; ++i) {
            const float x = i % 5 == 0 ? special[rng() % 8] : i % 3 == 0 ? float(int(u(rng)) / 100) : u(rng);
            keys[i] = (uint64_t(lw::float_order(x)) << 32) | i;
        }
        std::vector<uint64_t> expected = keys;
        std::sort(expected.begin(), expected.end());
        lw::sort_indexed_keys(keys);
        EXPECT_EQ(keys, expected) << n;
    }
    // float_order keeps the floats' order.
    EXPECT_LT(lw::float_order(-INFINITY), lw::float_order(-1.0f));
    EXPECT_LT(lw::float_order(-1.0f), lw::float_order(-0.0f));
    EXPECT_LE(lw::float_order(-0.0f), lw::float_order(0.0f));
    EXPECT_LT(lw::float_order(0.0f), lw::float_order(1e-40f));
    EXPECT_LT(lw::float_order(1.0f), lw::float_order(INFINITY));
}

TEST(Intersect, TiltedPairHandComputed) {
    // T0 in z = 0 (x + y <= 2); T1 in the plane x + z = 1 (45 degrees).
    // Their line is x = 1, z = 0. T1 cuts it from the midpoints of its two
    // edges through z = 0: y in [0.5, 1.75]; T0 holds y in [0, 1] there.
    lw::Scene s;
    add_mesh(s, {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {{{0, 1, 2}}});
    add_mesh(s, {{2, 0.5, -1}, {0, 0.5, 1}, {0, 3, 1}}, {{{0, 1, 2}}});
    const auto segs = lw::intersection_segments(s, 1e-9, 1);
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_EQ(segs[0].tri[0], 0u);
    EXPECT_EQ(segs[0].tri[1], 1u);
    EXPECT_NEAR(glm::length(segs[0].A - dvec3(1, 0.5, 0)), 0.0, 1e-15);  // T1's edge through T0
    EXPECT_NEAR(glm::length(segs[0].B - dvec3(1, 1, 0)), 0.0, 1e-15);    // T0's hypotenuse through T1
    // The other triangle order gives the same segment, A < B as before.
    lw::Scene r;
    add_mesh(r, {{2, 0.5, -1}, {0, 0.5, 1}, {0, 3, 1}}, {{{2, 0, 1}}});
    add_mesh(r, {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {{{1, 2, 0}}});
    const auto segs2 = lw::intersection_segments(r, 1e-9, 1);
    ASSERT_EQ(segs2.size(), 1u);
    EXPECT_NEAR(glm::length(segs2[0].A - dvec3(1, 0.5, 0)), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(segs2[0].B - dvec3(1, 1, 0)), 0.0, 1e-15);
    // The same pair inside one instance: a self-intersection, found too.
    lw::Scene one;
    add_mesh(one, {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 0.5, -1}, {0, 0.5, 1}, {0, 3, 1}}, {{{0, 1, 2}}, {{3, 4, 5}}});
    const auto segs3 = lw::intersection_segments(one, 1e-9, 1);
    ASSERT_EQ(segs3.size(), 1u);
    EXPECT_EQ(segs3[0].A, segs[0].A);
    EXPECT_EQ(segs3[0].B, segs[0].B);
    // Two bodies in one instance (no shared vertex between them) are two
    // surfaces: kept when surfaces do not cross themselves.
    EXPECT_EQ(lw::intersection_segments(one, 1e-9, 1, 0.0, false).size(), 1u);
    // Linked by a third triangle (a vertex of each), the pair is one
    // connected surface crossing itself: found only with within_surface.
    lw::Scene linked;
    add_mesh(linked, {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 0.5, -1}, {0, 0.5, 1}, {0, 3, 1}, {5, 5, 5}},
             {{{0, 1, 2}}, {{3, 4, 5}}, {{1, 3, 6}}});
    ASSERT_EQ(lw::intersection_segments(linked, 1e-9, 1).size(), 1u);
    EXPECT_EQ(lw::intersection_segments(linked, 1e-9, 1)[0].A, segs[0].A);
    EXPECT_TRUE(lw::intersection_segments(linked, 1e-9, 2, 0.0, false).empty());
    // The planes meet at 45 degrees: kept with a minimum angle of 44, not 46.
    EXPECT_EQ(lw::intersection_segments(s, 1e-9, 1, 44.0).size(), 1u);
    EXPECT_TRUE(lw::intersection_segments(s, 1e-9, 1, 46.0).empty());
    lw::IntersectionSeg g;
    EXPECT_TRUE(lw::triangle_crossing(s, 0, 1, 1e-9, g, 44.0));
    EXPECT_FALSE(lw::triangle_crossing(s, 0, 1, 1e-9, g, 46.0));
}

TEST(Intersect, SharedVertexGivesNothing) {
    // T1 starts at T0's corner (0.5, 0.5, 0) and passes through T0 (its far
    // edge from z = 1 to z = -1). With its own copy of that vertex it crosses
    // T0 from there to where T0's edge x + y = 3 meets T1's plane ...
    const std::vector<dvec3> t0 = {{0.5, 0.5, 0}, {3, 0, 0}, {0, 3, 0}}, t1 = {{0.5, 0.5, 0}, {2, 2, 1}, {2, 1, -1}};
    lw::Scene apart;
    add_mesh(apart, t0, {{{0, 1, 2}}});
    add_mesh(apart, t1, {{{0, 1, 2}}});
    const auto segs = lw::intersection_segments(apart, 1e-9, 1);
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_EQ(segs[0].A, dvec3(0.5, 0.5, 0));
    // (T1's plane -2 (x - 0.5) + 3 (y - 0.5) - 1.5 z = 0 meets x + y = 3, z = 0 at (1.7, 1.3).)
    EXPECT_NEAR(glm::length(segs[0].B - dvec3(1.7, 1.3, 0)), 0.0, 1e-15);
    // ... but as one welded vertex of one instance they share it: nothing.
    lw::Scene shared;
    add_mesh(shared, {t0[0], t0[1], t0[2], t1[1], t1[2]}, {{{0, 1, 2}}, {{0, 3, 4}}});
    lw::IntersectionSeg out;
    EXPECT_FALSE(lw::triangle_crossing(shared, 0, 1, 1e-9, out));
    EXPECT_TRUE(lw::intersection_segments(shared, 1e-9, 1).empty());
}

TEST(Intersect, BoxThroughBox) {
    // B = [1,3] x [0.5,1.5] x [0.3,1.1] pushed through the +x face of A =
    // [0,2]^3: the loop is the rectangle x = 2, y in [0.5, 1.5], z in
    // [0.3, 1.1], perimeter 2 (1 + 0.8) = 3.6.
    lw::Scene s;
    lwtest::add_box(s, {0, 0, 0}, {2, 2, 2});
    lwtest::add_box(s, {1, 0.5, 0.3}, {3, 1.5, 1.1}, true);
    const auto segs = lw::intersection_segments(s, tol_of(s), 1);
    ASSERT_FALSE(segs.empty());
    EXPECT_NEAR(total_length(segs), 3.6, 1e-12);
    for (const auto& g : segs)
        for (dvec3 P : {g.A, g.B}) {
            EXPECT_NEAR(P.x, 2.0, 1e-15);
            const double off = std::min({std::abs(P.y - 0.5), std::abs(P.y - 1.5), std::abs(P.z - 0.3), std::abs(P.z - 1.1)});
            EXPECT_LT(off, 1e-15) << P.y << " " << P.z;  // on the rectangle
            EXPECT_TRUE(P.y > 0.5 - 1e-15 && P.y < 1.5 + 1e-15 && P.z > 0.3 - 1e-15 && P.z < 1.1 + 1e-15);
        }
    for (dvec3 corner : {dvec3(2, 0.5, 0.3), dvec3(2, 1.5, 0.3), dvec3(2, 1.5, 1.1), dvec3(2, 0.5, 1.1)})
        EXPECT_TRUE(has_endpoint(segs, corner)) << corner.y << " " << corner.z;
    // Every pair is one of A's triangles (0..11) with one of B's (12..23).
    for (const auto& g : segs) {
        EXPECT_LT(g.tri[0], 12u);
        EXPECT_GE(g.tri[1], 12u);
    }
    // The pieces chain into one closed loop.
    const auto lines = lw::chain_segments(segs);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(lines[0].closed);
    EXPECT_EQ(lines[0].points.size(), segs.size() + 1);
}

TEST(Intersect, CylinderThroughPlane) {
    // A capped 24-sided cylinder, y in [-1, 1.3], through the square y = 0:
    // the cut is the 24-gon of radius 0.8 (vertices where the cylinder's
    // vertical edges pierce the plane; its other ends lie on the 24-gon's
    // sides, where triangle diagonals cross).
    const int n = 24;
    const double r = 0.8, phase = 0.05;
    lw::Scene s;
    add_cylinder(s, 0, 0, r, -1, 1.3, n, phase);
    add_plane(s, 0, 2);
    const auto segs = lw::intersection_segments(s, tol_of(s), 2);
    EXPECT_NEAR(total_length(segs), ngon_perimeter(n, r), 1e-12);
    for (const auto& g : segs)
        for (dvec3 P : {g.A, g.B}) {
            EXPECT_NEAR(P.y, 0.0, 1e-15);
            EXPECT_LT(ngon_distance(P.x, P.z, n, r, phase), 1e-14);
        }
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n + phase;
        EXPECT_TRUE(has_endpoint(segs, {r * std::cos(a), 0, r * std::sin(a)}, 1e-14)) << i;
    }
    const auto lines = lw::chain_segments(segs);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(lines[0].closed);
}

TEST(Intersect, PipeThroughPlate) {
    // A 16-sided pipe (radii 1 and 0.6, y in [-1, 1]) through the plate
    // [-2,2] x [-0.1,0.2] x [-2,2]: four 16-gons, at y = -0.1 and 0.2, of
    // the two radii.
    const int n = 16;
    lw::Scene s;
    add_pipe(s, 1.0, 0.6, -1, 1, n);
    lwtest::add_box(s, {-2, -0.1, -2}, {2, 0.2, 2});
    const auto segs = lw::intersection_segments(s, tol_of(s), 1);
    EXPECT_NEAR(total_length(segs), 2 * (ngon_perimeter(n, 1.0) + ngon_perimeter(n, 0.6)), 1e-12);
    const auto lines = lw::chain_segments(segs);
    ASSERT_EQ(lines.size(), 4u);
    int seen[2][2] = {{0, 0}, {0, 0}};  // [face][radius]
    for (const auto& l : lines) {
        EXPECT_TRUE(l.closed);
        const double y = l.points[0].y;
        const double rad = std::hypot(l.points[0].x, l.points[0].z);
        const bool outer = rad > 0.8;
        for (dvec3 P : l.points) {
            EXPECT_NEAR(P.y, y, 1e-15);
            EXPECT_LT(ngon_distance(P.x, P.z, n, outer ? 1.0 : 0.6, 0.1), 1e-14);
        }
        ASSERT_TRUE(std::abs(y + 0.1) < 1e-15 || std::abs(y - 0.2) < 1e-15) << y;
        ++seen[y > 0][outer];
    }
    EXPECT_EQ(seen[0][0] + seen[0][1] + seen[1][0] + seen[1][1], 4);
    EXPECT_TRUE(seen[0][0] == 1 && seen[0][1] == 1 && seen[1][0] == 1 && seen[1][1] == 1);
}

TEST(Intersect, ContactIsNoCrossing) {
    // A box resting on a plate: its side faces touch the plate's top along
    // its bottom edge; two boxes side by side share a face: nothing.
    lw::Scene s;
    lwtest::add_box(s, {-2, -0.2, -2}, {2, 0, 2});
    lwtest::add_box(s, {0, 0, 0}, {1, 1, 1});
    lwtest::add_box(s, {1, 0, 0}, {2, 1, 1}, true);
    const double tol = tol_of(s);
    EXPECT_TRUE(lw::intersection_segments(s, tol, 1).empty());
    // Sunk into the plate by less than the tolerance: still contact.
    lw::Scene sunk;
    lwtest::add_box(sunk, {-2, -0.2, -2}, {2, 0, 2});
    lwtest::add_box(sunk, {0, -0.5 * tol, 0}, {1, 1, 1});
    EXPECT_TRUE(lw::intersection_segments(sunk, tol, 1).empty());
    // Sunk by 100 tolerances: it crosses the plate's top in its 1 x 1 outline.
    lw::Scene deep;
    lwtest::add_box(deep, {-2, -0.2, -2}, {2, 0, 2});
    lwtest::add_box(deep, {0.3, -100 * tol, 0.1}, {1.3, 1, 1.1});
    const auto segs = lw::intersection_segments(deep, tol, 1);
    EXPECT_NEAR(total_length(segs), 4.0, 1e-12);
    for (const auto& g : segs) {
        EXPECT_NEAR(g.A.y, 0.0, 1e-15);
        EXPECT_NEAR(g.B.y, 0.0, 1e-15);
    }
    const auto lines = lw::chain_segments(segs);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(lines[0].closed);
}

TEST(Intersect, CoplanarGivesNothing) {
    // Two overlapping triangles in z = 0, and the same tilted by 1e-8 rad
    // about the x axis: nothing; tilted by 0.1 rad they cross.
    auto pair = [](double angle) {
        lw::Scene s;
        add_mesh(s, {{0, -1, 0}, {2, -1, 0}, {0, 1, 0}}, {{{0, 1, 2}}});
        const double c = std::cos(angle), si = std::sin(angle);
        add_mesh(s, {{0.5, -1 * c, -1 * si}, {3, 0.5 * c, 0.5 * si}, {0.5, 1 * c, 1 * si}}, {{{0, 1, 2}}});
        return s;
    };
    for (double angle : {0.0, 1e-8}) {
        const lw::Scene s = pair(angle);
        EXPECT_TRUE(lw::intersection_segments(s, tol_of(s), 1).empty()) << angle;
    }
    // Tilted: the line is the x axis (y = z = 0); T0 holds x in [0, 1] of it
    // (its side x + y = 1), T1 x in [0.5, 13/6].
    const lw::Scene s = pair(0.1);
    const auto segs = lw::intersection_segments(s, tol_of(s), 1);
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_NEAR(glm::length(segs[0].A - dvec3(0.5, 0, 0)), 0, 1e-15);
    EXPECT_NEAR(glm::length(segs[0].B - dvec3(1, 0, 0)), 0, 1e-15);
}

TEST(Intersect, SameForEveryThreadCountAndAsBruteForce) {
    // Random interpenetrating boxes plus spheres through them: the grid finds
    // exactly the pairs an all-pairs loop finds, in the same order, with
    // the same bits, for 1, 2 and 3 threads.
    lw::Scene s = lwtest::random_boxes(11, 40);
    lwtest::add_sphere(s, {0.3, 0.2, 0.1}, 1.3, 24, 12);
    lwtest::add_sphere(s, {-1.1, 0.4, 0.7}, 0.9, 16, 8);
    const double tol = tol_of(s);
    std::vector<lw::IntersectionSeg> brute;
    for (uint32_t i = 0; i < s.triangles.size(); ++i)
        for (uint32_t j = i + 1; j < s.triangles.size(); ++j) {
            lw::IntersectionSeg g;
            if (lw::triangle_crossing(s, i, j, tol, g)) brute.push_back(g);
        }
    ASSERT_GT(brute.size(), 200u);
    for (int threads : {1, 2, 3}) {
        const auto segs = lw::intersection_segments(s, tol, threads);
        ASSERT_EQ(segs.size(), brute.size()) << threads;
        for (size_t k = 0; k < segs.size(); ++k) {
            EXPECT_EQ(segs[k].tri[0], brute[k].tri[0]);
            EXPECT_EQ(segs[k].tri[1], brute[k].tri[1]);
            EXPECT_EQ(segs[k].A, brute[k].A);
            EXPECT_EQ(segs[k].B, brute[k].B);
            EXPECT_TRUE(segs[k].A.x <= segs[k].B.x);
        }
    }
}

TEST(Intersect, ChainsBreakWhereThreeMeet) {
    // Three segments from one point (a Y) and a separate open segment:
    // four open chains; the Y's point is one end of three of them.
    auto seg = [](dvec3 A, dvec3 B) {
        lw::IntersectionSeg g;
        g.A = A;
        g.B = B;
        return g;
    };
    const dvec3 O{0, 0, 0};
    const std::vector<lw::IntersectionSeg> segs = {seg(O, {1, 0, 0}), seg({0, 1, 0}, {0, 2, 0}), seg(O, {0, 1, 0}),
                                                   seg({-1, 0, 0}, O), seg({5, 5, 5}, {6, 5, 5})};
    const auto lines = lw::chain_segments(segs);
    ASSERT_EQ(lines.size(), 4u);
    // Ends in lexicographic order: (-1,0,0) first, then O's three.
    EXPECT_EQ(lines[0].points, (std::vector<dvec3>{{-1, 0, 0}, O}));
    EXPECT_EQ(lines[1].points, (std::vector<dvec3>{O, {1, 0, 0}}));
    EXPECT_EQ(lines[2].points, (std::vector<dvec3>{O, {0, 1, 0}, {0, 2, 0}}));
    EXPECT_EQ(lines[3].points, (std::vector<dvec3>{{5, 5, 5}, {6, 5, 5}}));
    for (const auto& l : lines) EXPECT_FALSE(l.closed);
}

}  // namespace

namespace {

TEST(Intersect, EngineSameForEveryThreadCountAndComplete) {
    // The corpus engine (110k triangles, several grid workers): the same
    // segments, bit for bit, for 1, 2 and 3 threads; each one is what the
    // single-pair test gives; and for a sample of triangles, every pair an
    // all-pairs loop finds is among them.
    const std::string f = std::string(LW_SHARED_DIR) + "/corpus/models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    if (!std::ifstream(f)) GTEST_SKIP() << "no corpus engine at " << f;
    const lw::Scene s = lw::load_gltf(f);
    const double tol = tol_of(s);
    const auto segs = lw::intersection_segments(s, tol, 1);
    ASSERT_GT(segs.size(), 1000u);
    for (int threads : {2, 3}) {
        const auto other = lw::intersection_segments(s, tol, threads);
        ASSERT_EQ(other.size(), segs.size());
        for (size_t k = 0; k < segs.size(); ++k)
            ASSERT_TRUE(other[k].tri[0] == segs[k].tri[0] && other[k].tri[1] == segs[k].tri[1] &&
                        other[k].A == segs[k].A && other[k].B == segs[k].B);
    }
    for (size_t k = 0; k < segs.size(); k += 97) {
        lw::IntersectionSeg g;
        ASSERT_TRUE(lw::triangle_crossing(s, segs[k].tri[0], segs[k].tri[1], tol, g));
        EXPECT_TRUE(g.A == segs[k].A && g.B == segs[k].B);
    }
    std::set<std::pair<uint32_t, uint32_t>> found;
    for (const auto& g : segs) found.insert({g.tri[0], g.tri[1]});
    size_t checked = 0;
    for (uint32_t i = 0; i < s.triangles.size(); i += 2203)  // 51 triangles, the pairs of some found below
        for (uint32_t j = 0; j < s.triangles.size(); ++j) {
            lw::IntersectionSeg g;
            if (j == i || !lw::triangle_crossing(s, i, j, tol, g)) continue;
            EXPECT_TRUE(found.count({std::min(i, j), std::max(i, j)})) << i << " " << j;
            ++checked;
        }
    EXPECT_GT(checked, 0u);
}

}  // namespace
