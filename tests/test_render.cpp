// Whole scenes through render(): edges you can count, splits you can
// place by hand, and the fast path against the brute-force one.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "linework/linework.hpp"
#include "same_lines.hpp"
#include "scenes.hpp"

using lw::dvec2;
using lw::dvec3;
using lwtest::add_box;
using lwtest::look;

namespace {

size_t count(const lw::Drawing& d, bool visible, lw::EdgeKind k) {
    return size_t(std::count_if(d.lines.begin(), d.lines.end(),
                                [&](const lw::Polyline& p) { return p.visible == visible && p.kind == k; }));
}

// Pixel of P by GLM's lookAt: an implementation independent of ours.
dvec2 glm_pixel(dvec3 eye, dvec3 target, double fov, int w, int h, dvec3 P) {
    const glm::dmat4 V = glm::lookAtRH(eye, target, dvec3(0, 1, 0));
    const glm::dvec4 v = V * glm::dvec4(P, 1.0);
    const double k = (h / 2.0) / std::tan(glm::radians(fov) / 2.0);
    return {w / 2.0 + k * v.x / -v.z, h / 2.0 - k * v.y / -v.z};
}

bool near_pt(dvec2 a, dvec2 b, double tol = 1e-6) { return glm::length(a - b) <= tol; }

TEST(Render, UnitCubeShowsNineEdges) {
    for (bool flip : {false, true}) {
        lw::Scene s;
        add_box(s, {0, 0, 0}, {1, 1, 1}, flip);
        const dvec3 eye{3, 2, 4}, target{0.5, 0.5, 0.5};
        lw::RenderOptions opt;
        opt.keep_hidden = true;
        const lw::Drawing d = lw::render(s, look(eye, target), opt);
        EXPECT_EQ(count(d, true, lw::EdgeKind::silhouette), 6u);
        EXPECT_EQ(count(d, true, lw::EdgeKind::crease), 3u);
        EXPECT_EQ(count(d, false, lw::EdgeKind::crease), 3u);
        EXPECT_EQ(d.lines.size(), 12u);
        // Every endpoint is a corner of the cube where GLM puts it.
        std::vector<dvec2> corners;
        for (int i = 0; i < 8; ++i)
            corners.push_back(glm_pixel(eye, target, 45, 800, 600, {double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)}));
        for (const lw::Polyline& p : d.lines)
            for (dvec2 q : p.points)
                EXPECT_TRUE(std::any_of(corners.begin(), corners.end(), [&](dvec2 c) { return near_pt(c, q); }))
                    << q.x << "," << q.y;
        // The corner (0,0,0) is hidden: the three hidden edges meet there.
        for (const lw::Polyline& p : d.lines)
            if (!p.visible) {
                EXPECT_TRUE(near_pt(p.points[0], corners[0]) || near_pt(p.points[1], corners[0]));
            }
    }
}

TEST(Render, BoxHalfBehindAnother) {
    // Front box [0,1]^3, back box x in [0.5,1.5] at z in [-2,-1]; eye on the axis x = y = 0.5.
    lw::Scene s;
    add_box(s, {0, 0, 0}, {1, 1, 1});
    add_box(s, {0.5, 0, -2}, {1.5, 1, -1});
    const dvec3 eye{0.5, 0.5, 5}, target{0.5, 0.5, 0};
    const lw::Drawing d = lw::render(s, look(eye, target, 800, 800, 60), {});
    // The back box's front-top edge (y = 1, z = -1) is hidden left of x = 1.25,
    // where it passes behind the front box's top-right corner (1, 1, 1):
    // paper x of (1,1,1) is 0.5/4 = 0.125 = (x - 0.5)/6 at z = -1.
    const dvec2 split = glm_pixel(eye, target, 60, 800, 800, {1.25, 1, -1});
    const dvec2 end = glm_pixel(eye, target, 60, 800, 800, {1.5, 1, -1});
    bool found = false;
    for (const lw::Polyline& p : d.lines)
        if (near_pt(p.points[0], split, 1e-6) && near_pt(p.points[1], end, 1e-6)) found = true;
    EXPECT_TRUE(found);
    for (const lw::Polyline& p : d.lines) EXPECT_TRUE(p.visible);
}

TEST(Render, CameraInsideARoomClipsAtTheNearPlane) {
    lw::Scene s;
    add_box(s, {-5, -5, -5}, {5, 5, 5});
    const lw::Camera cam = lw::make_camera(lw::make_frame({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, false), false,
                                           100.0, 1.0, 0.01, 400, 400);
    const lw::Drawing d = lw::render(s, cam, {});
    // The back wall's 4 edges and the 4 edges running from its corners past
    // the eye, cut at the near plane and then at the image's corners.
    ASSERT_EQ(d.lines.size(), 8u);
    for (const lw::Polyline& p : d.lines) {
        EXPECT_EQ(p.kind, lw::EdgeKind::crease);
        for (dvec2 q : p.points) {
            EXPECT_GE(q.x, 0.0);
            EXPECT_LE(q.x, 400.0);
            EXPECT_GE(q.y, 0.0);
            EXPECT_LE(q.y, 400.0);
        }
    }
    const double k = 200.0 / std::tan(glm::radians(50.0));
    size_t to_corner = 0;
    for (const lw::Polyline& p : d.lines) {
        const dvec2 a = p.points[0], b = p.points[1];
        auto at_corner = [](dvec2 q) {
            auto on = [](double v) { return std::abs(v) < 1e-9 || std::abs(v - 400.0) < 1e-9; };
            return on(q.x) && on(q.y);
        };
        to_corner += at_corner(glm::length(a - dvec2(200)) > glm::length(b - dvec2(200)) ? a : b);
        for (dvec2 q : {a, b})
            if (!at_corner(q)) {
                EXPECT_NEAR(std::abs(q.x - 200.0), k, 1e-9);  // back wall corner at paper (+-1, +-1)
                EXPECT_NEAR(std::abs(q.y - 200.0), k, 1e-9);
            }
    }
    EXPECT_EQ(to_corner, 4u);
}

TEST(Render, OccluderInFrontOfTheNearPlaneStillHides) {
    // A wall at s = 0.5 between the eye and a box, with near = 2: the wall is
    // not drawn but it hides the box completely.
    lw::Scene s;
    add_box(s, {-10, -10, -0.6}, {10, 10, -0.5});
    add_box(s, {-1, -1, -6}, {1, 1, -4});
    const lw::Camera cam = lw::make_camera(lw::make_frame({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, false), false,
                                           60.0, 1.0, 2.0, 400, 400);
    EXPECT_TRUE(lw::render(s, cam, {}).lines.empty());
}

TEST(Render, InterpenetratingBoxesSplitWhereTheEdgePierces) {
    lw::Scene s;
    add_box(s, {0, 0, 0}, {2, 1, 1});
    add_box(s, {1, 0.25, 0.25}, {3, 0.75, 0.75});
    // Seen from the right, where the face x = 2 the thin box leaves by faces the eye.
    const dvec3 eye{6, 3, 4}, target{1.5, 0.5, 0.5};
    const lw::Drawing d = lw::render(s, look(eye, target), {});
    // The thin box's edge y = z = 0.75 leaves the big box through x = 2.
    const dvec2 exit = glm_pixel(eye, target, 45, 800, 600, {2, 0.75, 0.75});
    const dvec2 end = glm_pixel(eye, target, 45, 800, 600, {3, 0.75, 0.75});
    // It shows from a hair inside: a face within 1e-5 of the scene diagonal
    // in front of a point does not hide it (conv. 5), here 0.01 px.
    bool found = false;
    for (const lw::Polyline& p : d.lines)
        if ((near_pt(p.points[0], exit, 0.05) && near_pt(p.points[1], end)) ||
            (near_pt(p.points[1], exit, 0.05) && near_pt(p.points[0], end)))
            found = p.visible;
    EXPECT_TRUE(found);
    // Nothing of the thin box is drawn left of x = 2's image.
    const dvec2 inside = glm_pixel(eye, target, 45, 800, 600, {1.5, 0.75, 0.75});
    for (const lw::Polyline& p : d.lines) {
        const dvec2 a = p.points[0], b = p.points[1];
        const double t = glm::dot(inside - a, b - a) / glm::dot(b - a, b - a);
        if (t > 0 && t < 1) {
            EXPECT_GT(glm::length(a + t * (b - a) - inside), 0.5);
        }
    }
}

TEST(Render, OrthographicFrontViewOfABoxIsItsRectangle) {
    lw::Scene s;
    add_box(s, {-1, -0.5, -2}, {1, 0.5, 2});
    const lw::Camera cam = lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), true, 0,
                                           1.0, 0.01, 400, 400);
    lw::RenderOptions opt;
    const lw::Drawing d = lw::render(s, cam, opt);
    // k = 200 px per unit: a rectangle 400 x 200 px centred in the image; the
    // back edges lie exactly behind the front ones and are hidden.
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (const lw::Polyline& p : d.lines)
        for (dvec2 q : p.points) {
            lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x);
            lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
        }
    EXPECT_DOUBLE_EQ(lo_x, 0.0);
    EXPECT_DOUBLE_EQ(hi_x, 400.0);
    EXPECT_DOUBLE_EQ(lo_y, 100.0);
    EXPECT_DOUBLE_EQ(hi_y, 300.0);
    EXPECT_EQ(d.lines.size(), 4u);
}

TEST(Render, LeftHandedDrawsTheSamePicture) {
    const lw::Scene s = lwtest::random_boxes(7, 12);
    const lw::Drawing r = lw::render(s, look({6, 4, 9}, {0, 0, 0}, 640, 480, 45, false), {});
    const lw::Drawing l = lw::render(s, look({6, 4, 9}, {0, 0, 0}, 640, 480, 45, true), {});
    ASSERT_EQ(r.lines.size(), l.lines.size());
    for (size_t i = 0; i < r.lines.size(); ++i) EXPECT_EQ(r.lines[i].points, l.lines[i].points);
}

TEST(Render, FastPathEqualsBruteForceOnRandomScenes) {
    size_t hidden_whole = 0;  // edges the fast path did not split (behind one face)
    for (unsigned seed = 1; seed <= 12; ++seed) {
        const lw::Scene s = lwtest::random_boxes(seed, 25);
        const bool ortho = seed % 4 == 0;
        const lw::Frame f = lw::make_frame({7.0 - seed, 5, 9}, dvec3(0) - dvec3(7.0 - seed, 5, 9), {0, 1, 0}, false);
        const lw::Camera cam = lw::make_camera(f, ortho, 50, 5.0, 0.01, 700, 500);
        lw::RenderOptions fast, brute;
        fast.keep_hidden = brute.keep_hidden = true;
        fast.all_edges = brute.all_edges = seed % 3 == 0;
        brute.brute = true;
        const lw::Drawing a = lw::render(s, cam, fast), b = lw::render(s, cam, brute);
        SCOPED_TRACE(testing::Message() << "seed " << seed);
        lwtest::expect_same_lines(a, b);
        EXPECT_GT(a.lines.size(), 20u);
        hidden_whole += a.stats.hidden_whole;
    }
    EXPECT_GT(hidden_whole, 20u);  // the shortcut was tested too
}

TEST(Edges, TJunctionChordInsideAFlatFaceIsNotDrawn) {
    // A square split into a big triangle and two small ones meeting at a
    // T-junction on the big triangle's long side: the three sides along the
    // T are boundaries topologically, but lie inside the flat face.
    lw::Scene s;
    s.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 0}};
    // Big triangle 0-1-2 has the diagonal 0-2; triangles 0-4-3 and 4-2-3 have 0-4 and 4-2 along it.
    s.triangles = {{{0, 1, 2}, 0}, {{0, 4, 3}, 0}, {{4, 2, 3}, 0}};
    s.instances = {{0, 0, 0, 5, 0, 3}};
    const lw::Camera cam = look({1, 1, 5}, {1, 1, 0}, 400, 400);
    const lw::Drawing d = lw::render(s, cam, {});
    // Only the square's outline: 4 sides, one of them (0-3 .. ) per boundary edge.
    ASSERT_EQ(d.lines.size(), 4u);
    for (const lw::Polyline& p : d.lines) EXPECT_EQ(p.kind, lw::EdgeKind::boundary);
}

TEST(Edges, CreaseAngleDecidesCreases) {
    lw::Scene s;
    add_box(s, {0, 0, 0}, {1, 1, 1});
    lw::RenderOptions opt;
    opt.crease_deg = 95;  // a cube's 90-degree folds are no longer creases
    const lw::Drawing d = lw::render(s, look({3, 2, 4}, {0.5, 0.5, 0.5}), opt);
    EXPECT_EQ(d.lines.size(), 6u);  // the silhouette only
}

}  // namespace

namespace {

TEST(Render, SameLinesForEveryThreadCount) {
    const lw::Scene s = lwtest::random_boxes(99, 150);  // ~1800 edges: several chunks
    lw::RenderOptions one, many;
    one.threads = 1;
    many.threads = 5;
    one.keep_hidden = many.keep_hidden = true;
    const lw::Camera cam = look({9, 6, 11}, {0, 0, 0});
    const lw::Drawing a = lw::render(s, cam, one), b = lw::render(s, cam, many);
    ASSERT_EQ(a.lines.size(), b.lines.size());
    EXPECT_GT(a.lines.size(), 600u);
    for (size_t i = 0; i < a.lines.size(); ++i) {
        EXPECT_EQ(a.lines[i].points, b.lines[i].points);
        EXPECT_EQ(a.lines[i].edge, b.lines[i].edge);
    }
}

}  // namespace

namespace {

TEST(Render, FastPathEqualsBruteForceOnASmoothMeshWithFewDrawnEdges) {
    // Few drawn edges for many triangles: pierce candidates come from the
    // image grid rather than the world grid; the lines must not change.
    lw::Scene s;
    lwtest::add_sphere(s, {0, 0, 0}, 1.0, 96, 48);
    lwtest::add_box(s, {0.3, -0.4, -0.2}, {1.6, 0.2, 0.5});  // pushed into the sphere
    lwtest::add_sphere(s, {-0.8, 0.9, -1.5}, 0.6, 64, 32);   // partly behind
    lw::RenderOptions fast, brute;
    fast.keep_hidden = brute.keep_hidden = true;
    brute.brute = true;
    const lw::Camera cam = look({2.5, 1.5, 4.0}, {0, 0, 0});
    const lw::Drawing a = lw::render(s, cam, fast), b = lw::render(s, cam, brute);
    lwtest::expect_same_lines(a, b);
    EXPECT_GT(a.stats.pierces, 0u);
    EXPECT_GT(a.lines.size(), 100u);
}

}  // namespace
