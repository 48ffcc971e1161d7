// Visibility worked by hand: quantitative invisibility (occlusion_level),
// how many occluding triangles lie between the eye and a point, and conv.
// 5's touch tolerance where a line passes through a face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "same_lines.hpp"
#include "scenes.hpp"
#include "stages.hpp"

namespace {

// Three quads parallel to the image plane at z = 1, 2, 3, each two
// triangles over y in [-1, 1], starting at x = -2.5, -1.5, -0.5 and all
// ending at x = 2.5 (their diagonals cross y = 0 at x = 0, 0.5, 1). The
// eye looks down -z from (0, 0, 10) at the line y = 0, z = 0 behind them.
lw::Scene three_quads(bool duplicate_last) {
    lw::Scene s;
    auto quad = [&](double x0, double z) {
        const uint32_t b = uint32_t(s.positions.size()), id = uint32_t(s.instances.size());
        s.positions.insert(s.positions.end(), {{x0, -1, z}, {2.5, -1, z}, {2.5, 1, z}, {x0, 1, z}});
        s.triangles.push_back({{b, b + 1, b + 2}, id});
        s.triangles.push_back({{b, b + 2, b + 3}, id});
        s.instances.push_back({id, 0, b, 4, uint32_t(s.triangles.size()) - 2, 2});
    };
    quad(-2.5, 1);
    quad(-1.5, 2);
    quad(-0.5, 3);
    if (duplicate_last) quad(-0.5, 3);
    s.positions.insert(s.positions.end(), {{-3, 0, 0}, {3, 0, 0}});  // the bounds reach the line
    return s;
}

int level_at(const lw::Occluders& occ, const lw::Camera& cam, double x, int max_level) {
    const lw::dvec3 P{x, 0, 0};
    return lw::occlusion_level(occ, P, lw::to_pixel(cam, P), nullptr, 0, max_level);
}

}  // namespace

TEST(OcclusionLevel, CountsQuadsInFrontAlongTheLine) {
    const lw::Frame f = lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false);
    for (bool ortho : {false, true})
        for (bool brute : {false, true}) {
            SCOPED_TRACE(testing::Message() << "ortho " << ortho << " brute " << brute);
            const lw::Camera cam = lw::make_camera(f, ortho, 40.0, 4.0, 1e-3, 400, 400);
            const lw::Scene s = three_quads(false);
            const lw::Occluders occ = lw::build_occluders(s, cam, lw::scene_bounds(s).diagonal(), brute, 1);
            // Perspective: the ray to (x, 0, 0) meets z = k at x (10 - k)/10,
            // e.g. x = -2 at -1.8, -1.6, -1.4: inside quad 1 only.
            EXPECT_EQ(level_at(occ, cam, -2.8, 5), 0);
            EXPECT_EQ(level_at(occ, cam, -2.0, 5), 1);
            EXPECT_EQ(level_at(occ, cam, -1.0, 5), 2);
            EXPECT_EQ(level_at(occ, cam, 2.0, 5), 3);
            // Counting stops past max_level: min(count, max_level + 1).
            EXPECT_EQ(level_at(occ, cam, 2.0, 1), 2);
            EXPECT_EQ(level_at(occ, cam, 2.0, 0), 1);
            EXPECT_EQ(level_at(occ, cam, -2.8, 0), 0);
            // Level 0 is exactly "not hidden".
            for (double x : {-2.8, -2.0, -1.0, 2.0}) {
                const lw::dvec3 P{x, 0, 0};
                EXPECT_EQ(lw::is_hidden(occ, P, lw::to_pixel(cam, P), nullptr, 0), level_at(occ, cam, x, 0) > 0);
            }
        }
}

TEST(OcclusionLevel, CoplanarDuplicatesCountSeparately) {
    const lw::Camera cam = lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), false, 40.0,
                                           1.0, 1e-3, 400, 400);
    const lw::Scene s = three_quads(true);
    const lw::Occluders occ = lw::build_occluders(s, cam, lw::scene_bounds(s).diagonal(), false, 1);
    EXPECT_EQ(level_at(occ, cam, 2.0, 9), 4);
    EXPECT_EQ(level_at(occ, cam, -1.0, 9), 2);
}

TEST(OcclusionLevel, IncidentTrianglesNeverCount) {
    const lw::Camera cam = lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), false, 40.0,
                                           1.0, 1e-3, 400, 400);
    const lw::Scene s = three_quads(false);
    const lw::Occluders occ = lw::build_occluders(s, cam, lw::scene_bounds(s).diagonal(), false, 1);
    const lw::dvec3 P{2.0, 0, 0};
    const uint32_t own[] = {0, 4};  // quad 1's first triangle (covers x = 1.8, y = 0) and quad 3's first (1.4)
    EXPECT_EQ(lw::occlusion_level(occ, P, lw::to_pixel(cam, P), own, 2, 9), 1);
}

TEST(OcclusionLevel, TrianglesMetOnTheirCommonSideAreOneSurface) {
    // The segment to (0, 0, 0) meets quad 1 (z = 1) at x = 0, on its
    // diagonal: its two triangles are one surface, so 3 quads, not 4 hits.
    const lw::Camera cam = lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), false, 40.0,
                                           1.0, 1e-3, 400, 400);
    const lw::Scene s = three_quads(false);
    for (bool brute : {false, true}) {
        const lw::Occluders occ = lw::build_occluders(s, cam, lw::scene_bounds(s).diagonal(), brute, 1);
        EXPECT_EQ(level_at(occ, cam, 0.0, 9), 3);
    }
}

namespace {

// three_quads with the line y = 0, z = 0 from x = -3 to 3 as a LINES
// segment (drawn, never an occluder), rendered with levels lo..hi. The
// line's pieces as (x0, x1, level) in world x, recovered from the pixels
// (at depth 10, x = (px - 200) * 10 tan 20 deg / 200).
struct Piece {
    double x0, x1;
    int level;
    bool visible;
};
std::vector<Piece> line_pieces(int lo, int hi, int threads) {
    lw::Scene s = three_quads(false);
    const uint32_t a = uint32_t(s.positions.size()) - 2, id = uint32_t(s.instances.size());
    s.lines.push_back({{a, a + 1}, id});
    s.instances.push_back({id, 1, a, 2, uint32_t(s.triangles.size()), 0});
    lw::ViewRequest v;
    v.eye = {0, 0, 10};
    v.target = {0, 0, 0};
    v.fov_deg = 40.0;
    v.width = v.height = 400;
    lw::RenderOptions opt;
    opt.min_level = lo;
    opt.max_level = hi;
    opt.threads = threads;
    const lw::Drawing d = lw::render(s, lw::choose_camera(s, v), opt);
    std::vector<Piece> out;
    const double k = 10.0 * std::tan(20.0 * M_PI / 180.0) / 200.0;
    for (const lw::Polyline& p : d.lines)
        if (p.kind == lw::EdgeKind::line) {
            EXPECT_EQ(p.points.size(), 2u);
            const double x0 = (p.points.front().x - 200) * k, x1 = (p.points.back().x - 200) * k;
            out.push_back({std::min(x0, x1), std::max(x0, x1), p.level, p.visible});
        }
    std::sort(out.begin(), out.end(), [](const Piece& a, const Piece& b) { return a.x0 < b.x0; });
    return out;
}

}  // namespace

TEST(OcclusionLevel, RenderDrawsThePiecesOfTheAskedLevels) {
    // Quad k (z = k, from x0 = -2.5, -1.5, -0.5 to 2.5) covers the line
    // where x (10 - k) / 10 is in [x0, 2.5]: from x = 10 x0 / (10 - k) =
    // -25/9, -15/8, -5/7 to x = 25 / (10 - k) = 25/9, 25/8, 25/7.
    const std::vector<Piece> all = line_pieces(0, 9, 1);
    const std::vector<Piece> want = {{-3, -25.0 / 9, 0, true},      {-25.0 / 9, -15.0 / 8, 1, false},
                                     {-15.0 / 8, -5.0 / 7, 2, false}, {-5.0 / 7, 25.0 / 9, 3, false},
                                     {25.0 / 9, 3, 2, false}};
    ASSERT_EQ(all.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_NEAR(all[i].x0, want[i].x0, 1e-9);
        EXPECT_NEAR(all[i].x1, want[i].x1, 1e-9);
        EXPECT_EQ(all[i].level, want[i].level);
        EXPECT_EQ(all[i].visible, want[i].visible);
    }
    // Levels 1..2: the pieces behind one or two quads only.
    const std::vector<Piece> some = line_pieces(1, 2, 2);
    ASSERT_EQ(some.size(), 3u);
    EXPECT_EQ(some[0].level, 1);
    EXPECT_NEAR(some[1].x1, -5.0 / 7, 1e-9);
    EXPECT_NEAR(some[2].x0, 25.0 / 9, 1e-9);
    // Level 3 counted while asking for at most 2 levels: not mistaken for 2.
    for (const Piece& p : some) EXPECT_TRUE(p.x1 <= -5.0 / 7 + 1e-9 || p.x0 >= 25.0 / 9 - 1e-9);
    // Level 0 alone is the plain drawing's visible piece.
    const std::vector<Piece> zero = line_pieces(0, 0, 1);
    ASSERT_EQ(zero.size(), 1u);
    EXPECT_NEAR(zero[0].x1, -25.0 / 9, 1e-9);
}

// conv. 5's touch tolerance on a grazing crossing, worked by hand: a LINES
// segment from (-1, 0, 0.01) to (1, 0, -0.01), z = -0.01 x, passes under the
// plate z = 0 at x = 0, seen orthographically from +Z (px = 200 + 100 x).
// The plate hides it only where it is more than the tolerance tol = 1e-5 of
// the diagonal in front along the ray, here straight down: 0.01 x > tol, so
// the line is visible up to x = 100 tol and hidden after it.
TEST(Visibility, TouchToleranceOnAGrazingCrossingWorkedByHand) {
    for (int threads : {1, 2}) {
        lw::Scene s;
        lwtest::add_mesh(s, {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}}, {{{0, 1, 2}}, {{0, 2, 3}}});
        const uint32_t a = uint32_t(s.positions.size()), id = uint32_t(s.instances.size());
        s.positions.push_back({-1, 0, 0.01});
        s.positions.push_back({1, 0, -0.01});
        s.lines.push_back({{a, a + 1}, id});
        s.instances.push_back({id, 1, a, 2, uint32_t(s.triangles.size()), 0});
        const double tol = 1e-5 * std::sqrt(4.0 * 4.0 + 4.0 * 4.0 + 0.02 * 0.02);
        const lw::Camera cam =
            lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), true, 45, 2.0, 1e-3, 400, 400);
        lw::RenderOptions opt;
        opt.keep_hidden = true;
        opt.threads = threads;
        const lw::Drawing d = lw::render(s, cam, opt);
        std::vector<Piece> line;
        for (const lw::Polyline& p : d.lines)
            if (p.kind == lw::EdgeKind::line) {
                const double x0 = (p.points.front().x - 200) / 100, x1 = (p.points.back().x - 200) / 100;
                line.push_back({std::min(x0, x1), std::max(x0, x1), 0, p.visible});
            }
        std::sort(line.begin(), line.end(), [](const Piece& p, const Piece& q) { return p.x0 < q.x0; });
        ASSERT_EQ(line.size(), 2u);
        EXPECT_TRUE(line[0].visible);
        EXPECT_FALSE(line[1].visible);
        EXPECT_NEAR(line[0].x0, -1.0, 1e-12);
        EXPECT_NEAR(line[0].x1, 100 * tol, 1e-12);  // not at the crossing x = 0
        EXPECT_NEAR(line[1].x0, 100 * tol, 1e-12);
        EXPECT_NEAR(line[1].x1, 1.0, 1e-12);
    }
}

namespace {

// A line of its own (kind line) from a to b.
void add_line(lw::Scene& s, lw::dvec3 a, lw::dvec3 b) {
    const uint32_t v = uint32_t(s.positions.size()), id = uint32_t(s.instances.size());
    s.positions.push_back(a);
    s.positions.push_back(b);
    s.lines.push_back({{v, v + 1}, id});
    s.instances.push_back({id, 1, v, 2, uint32_t(s.triangles.size()), 0});
}

}  // namespace

TEST(Visibility, AnEdgeWhollyBehindNearerFacesIsNotSplitAndStaysHidden) {
    // The plate z = 1 over [-1.5, 1.5]^2, its diagonal from (-1.5, -1.5) to
    // (1.5, 1.5); triangle 0-1-2 holds the points with y < x. The eye looks
    // down -z from z = 10 (perspective, the plate's image is 10/9 as large at z = 0).
    for (bool ortho : {true, false}) {
        SCOPED_TRACE(testing::Message() << "ortho " << ortho);
        lw::Scene s;
        lwtest::add_mesh(s, {{-1.5, -1.5, 1}, {1.5, -1.5, 1}, {1.5, 1.5, 1}, {-1.5, 1.5, 1}}, {{{0, 1, 2}}, {{0, 2, 3}}});
        // Two more plates at z = 1 over y in [1.6, 1.9], abutting at x = 0 but not welded.
        lwtest::add_mesh(s, {{-1.5, 1.6, 1}, {0, 1.6, 1}, {0, 1.9, 1}, {-1.5, 1.9, 1}}, {{{0, 1, 2}}, {{0, 2, 3}}});
        lwtest::add_mesh(s, {{0, 1.6, 1}, {1.5, 1.6, 1}, {1.5, 1.9, 1}, {0, 1.9, 1}}, {{{0, 1, 2}}, {{0, 2, 3}}});
        add_line(s, {0.5, -1, 0}, {1.4, 0.5, 0});  // A: inside triangle 0-1-2's image, behind it
        add_line(s, {-1, 0.5, 0}, {1, -0.5, 0});   // B: across the diagonal, a side the two faces share
        add_line(s, {1, 0.5, 0}, {1.95, 0.5, 0});  // C: out from under the plate at x = 1.5 (5/3 perspective)
        add_line(s, {0.2, -1.3, 1 - 1e-6}, {1.3, -1, 1 - 1e-6});  // D: as A, but within the touch tolerance (5e-5) of the plate
        add_line(s, {-1, 1.75, 0.9}, {1, 1.75, 0.9});  // F: under the abutting plates, across their seam: no shared side
        const lw::Camera cam =
            lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), ortho, 45, 2.0, 1e-3, 400, 400);
        lw::RenderOptions opt, brute;
        opt.keep_hidden = brute.keep_hidden = true;
        brute.brute = true;
        const lw::Drawing d = lw::render(s, cam, opt), b = lw::render(s, cam, brute);
        EXPECT_EQ(d.stats.hidden_whole, 2u);  // A and B
        EXPECT_EQ(b.stats.hidden_whole, 0u);  // --brute never takes the shortcut
        // Every line as the reference draws it: A, B and F hidden whole, C
        // hidden then visible, D visible (a face within the tolerance does not hide).
        lwtest::expect_same_lines(d, b);
        std::vector<std::pair<double, bool>> line_runs;  // (first x, visible) of the kind-line runs
        for (const lw::Polyline& p : d.lines)
            if (p.kind == lw::EdgeKind::line) line_runs.push_back({p.points.front().x, p.visible});
        ASSERT_EQ(line_runs.size(), 6u);
        // The shortcut lines have one piece each and no ray: A and B.
        EXPECT_EQ(d.stats.pieces, b.stats.pieces);
        EXPECT_EQ(b.stats.rays - d.stats.rays, 2u);
        EXPECT_FALSE(line_runs[0].second);  // A
        EXPECT_FALSE(line_runs[1].second);  // B
        EXPECT_FALSE(line_runs[2].second);  // C, under the plate
        EXPECT_TRUE(line_runs[3].second);   // C, beyond it
        EXPECT_TRUE(line_runs[4].second);   // D
        EXPECT_FALSE(line_runs[5].second);  // F: cut at the seam (the plates' boundaries), hidden on both sides: one run
    }
}

TEST(Visibility, ShortcutUnderTessellatedFacesEqualsBruteForce) {
    // A finely tessellated sphere and box in front of a grid of lines, all
    // edges drawn: many lines lie under several faces side by side (walks
    // across shared sides, fans, silhouettes). The shortcut must change nothing.
    lw::Scene s;
    lwtest::add_sphere(s, {0, 0, 0}, 1.0, 48, 24);
    lwtest::add_box(s, {-1.8, -0.5, -0.6}, {-0.6, 0.7, 0.4});
    for (int i = 0; i <= 20; ++i) {
        const double u = -1.5 + 0.15 * i;
        add_line(s, {u, -1.5, -2.0}, {u + 0.3, 1.5, -2.2});
        add_line(s, {-1.5, u, -2.1}, {1.5, u - 0.2, -1.9});
    }
    for (bool ortho : {false, true}) {
        SCOPED_TRACE(testing::Message() << "ortho " << ortho);
        const lw::Camera cam = lw::make_camera(
            lw::make_frame({0.4, 0.3, 6}, lw::dvec3(0.0) - lw::dvec3(0.4, 0.3, 6), {0, 1, 0}, false), ortho, 40, 3.5, 1e-3, 500, 500);
        lw::RenderOptions fast, brute;
        fast.keep_hidden = brute.keep_hidden = true;
        fast.all_edges = brute.all_edges = true;
        brute.brute = true;
        const lw::Drawing a = lw::render(s, cam, fast), b = lw::render(s, cam, brute);
        lwtest::expect_same_lines(a, b);
        EXPECT_GT(a.stats.hidden_whole, 1000u);
    }
}

// The cover test's exact float comparisons: float_floor(x) is the largest
// float <= x and float_ceil(x) the smallest float >= x, for doubles between
// floats, on floats, beyond the float range and at zero.
TEST(FloatBounds, FloorAndCeilAreTheNearestFloats) {
    const double xs[] = {0.0, -0.0, 1.0, 0.1, -0.1, 1.0 / 3.0, -2.0 / 3.0, 1e-50, -1e-50, 123456.789,
                         double(1.0f + 0x1p-23f), 1e39, -1e39, 1e300, -1e300, 3.4028235e38, 511.99999999};
    for (double x : xs) {
        const float lo = lw::float_floor(x), hi = lw::float_ceil(x);
        EXPECT_LE(double(lo), x) << x;
        EXPECT_GE(double(hi), x) << x;
        // Nothing between: the next float past either is on x's other side (or x is a float).
        if (double(lo) != x) {
            EXPECT_GT(double(std::nextafter(lo, HUGE_VALF)), x) << x;
        }
        if (double(hi) != x) {
            EXPECT_LT(double(std::nextafter(hi, -HUGE_VALF)), x) << x;
        }
        if (double(float(x)) == x) {
            EXPECT_TRUE(lo == float(x) && hi == float(x)) << x;
        }
    }
    EXPECT_EQ(lw::float_floor(1e300), 3.4028235e38f);  // the largest finite float
    EXPECT_EQ(lw::float_ceil(1e300), HUGE_VALF);
    EXPECT_EQ(lw::float_floor(0.1), 0.1f < 0.1 ? 0.1f : std::nextafter(0.1f, 0.0f));
}
