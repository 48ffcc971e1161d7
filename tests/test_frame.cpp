// Problems 1 and 2 (frame, depth, paper) against values worked by hand and
// against GLM's lookAt, an implementation we did not write.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "linework/linework.hpp"

using lw::dvec2;
using lw::dvec3;

namespace {

void expect_vec(dvec3 a, dvec3 b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Frame, LookingDownMinusZ) {
    const lw::Frame f = lw::make_frame({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, false);
    expect_vec(f.e1, {1, 0, 0});  // (0,0,-1) x (0,1,0)
    expect_vec(f.e2, {0, 1, 0});  // e1 x t^
    expect_vec(f.e3, {0, 0, 1});  // -t^
}

TEST(Frame, UpNotPerpendicularIsNormalized) {
    // t^ x u^ = (0,0,-1) x (0,1,1)/sqrt2 = (1/sqrt2, 0, 0): length 0.707 before normalizing.
    const lw::Frame f = lw::make_frame({0, 0, 0}, {0, 0, -2}, {0, 1, 1}, false);
    expect_vec(f.t_hat, {0, 0, -1});
    expect_vec(f.e1, {1, 0, 0});
    expect_vec(f.e2, {0, 1, 0});
    EXPECT_NEAR(glm::length(f.e1), 1.0, 1e-15);
}

TEST(Frame, BothHandedness) {
    // t = +X, u = (1,1,0): t^ x u^ = (0,0,1)/sqrt2 -> e1 = +Z, e2 = Z x X = +Y.
    const lw::Frame r = lw::make_frame({1, 2, 3}, {1, 0, 0}, {1, 1, 0}, false);
    const lw::Frame l = lw::make_frame({1, 2, 3}, {1, 0, 0}, {1, 1, 0}, true);
    expect_vec(r.e1, {0, 0, 1});
    expect_vec(r.e2, {0, 1, 0});
    expect_vec(r.e3, {-1, 0, 0});
    expect_vec(l.e1, {0, 0, 1});
    expect_vec(l.e2, {0, 1, 0});
    expect_vec(l.e3, {1, 0, 0});
    // d = (P - C).e3 changes sign with the handedness; the picture does not.
    const dvec3 P{5, 2, 3};
    EXPECT_DOUBLE_EQ(lw::depth(r, P), -4.0);
    EXPECT_DOUBLE_EQ(lw::depth(l, P), 4.0);
    const lw::Camera cr = lw::make_camera(r, false, 90, 1, 0.1, 100, 100);
    const lw::Camera cl = lw::make_camera(l, false, 90, 1, 0.1, 100, 100);
    const dvec3 Q{5, 3, 4};
    EXPECT_EQ(lw::to_pixel(cr, Q), lw::to_pixel(cl, Q));
}

TEST(Frame, UndefinedFramesAreErrors) {
    EXPECT_THROW(lw::make_frame({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, false), lw::Error);
    EXPECT_THROW(lw::make_frame({0, 0, 0}, {0, 0, -1}, {0, 0, 0}, false), lw::Error);
    EXPECT_THROW(lw::make_frame({0, 0, 0}, {0, 3, 0}, {0, 1, 0}, false), lw::Error);
    EXPECT_THROW(lw::make_frame({0, 0, 0}, {0, 3, 0}, {0, -2, 0}, false), lw::Error);
}

TEST(Project, DepthPaperAndPixelByHand) {
    const lw::Frame f = lw::make_frame({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, false);
    const dvec3 P{1, 2, -4};
    EXPECT_DOUBLE_EQ(lw::view_distance(f, P), 4.0);  // s
    EXPECT_DOUBLE_EQ(lw::depth(f, P), -4.0);         // d, right-handed
    // P' = C + P/4 = (0.25, 0.5, -1); O = (0,0,-1): x = 0.25, y = 0.5.
    const lw::Camera cam = lw::make_camera(f, false, 90.0, 1.0, 0.01, 200, 100);
    EXPECT_DOUBLE_EQ(cam.k, 50.0);  // (H/2)/tan(45 deg)
    const dvec2 xy = lw::paper(cam, P);
    EXPECT_DOUBLE_EQ(xy.x, 0.25);
    EXPECT_DOUBLE_EQ(xy.y, 0.5);
    const dvec2 px = lw::to_pixel(cam, P);
    EXPECT_DOUBLE_EQ(px.x, 112.5);  // 100 + 50 * 0.25
    EXPECT_DOUBLE_EQ(px.y, 25.0);   // 50 - 50 * 0.5
}

TEST(Project, OrthographicSkipsTheDivision) {
    const lw::Frame f = lw::make_frame({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, false);
    const lw::Camera cam = lw::make_camera(f, true, 0, 2.0, 0.01, 200, 100);
    EXPECT_DOUBLE_EQ(cam.k, 25.0);  // (H/2)/ymag
    const dvec2 px = lw::to_pixel(cam, {1, 2, -4});
    EXPECT_DOUBLE_EQ(px.x, 125.0);
    EXPECT_DOUBLE_EQ(px.y, 0.0);
}

TEST(Project, AgreesWithGlmLookAtOnAnOddView) {
    const dvec3 C{3.5, -1.25, 7.0}, target{-0.5, 0.75, 0.25}, up{0.3, 1.0, -0.2};
    const lw::Frame f = lw::make_frame(C, target - C, up, false);
    const glm::dmat4 V = glm::lookAtRH(C, target, up);
    expect_vec(f.e1, {V[0][0], V[1][0], V[2][0]});
    expect_vec(f.e2, {V[0][1], V[1][1], V[2][1]});
    expect_vec(f.e3, {V[0][2], V[1][2], V[2][2]});
    const lw::Camera cam = lw::make_camera(f, false, 37.0, 1.0, 0.01, 640, 480);
    const double k = 240.0 / std::tan(glm::radians(37.0) / 2.0);
    for (dvec3 P : {dvec3{0, 0, 0}, dvec3{1, -2, 0.5}, dvec3{-3, 1, -2}}) {
        const glm::dvec4 v = V * glm::dvec4(P, 1.0);
        const dvec2 px = lw::to_pixel(cam, P);
        EXPECT_NEAR(px.x, 320.0 + k * v.x / -v.z, 1e-9);
        EXPECT_NEAR(px.y, 240.0 - k * v.y / -v.z, 1e-9);
    }
}

}  // namespace
