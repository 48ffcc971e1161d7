// Problems 3 and 4 on their own, including every degenerate case.
#include <gtest/gtest.h>

#include "stages.hpp"

using lw::dvec2;
using lw::dvec3;

namespace {

std::vector<double> crossings(dvec2 P1, dvec2 P2, dvec2 Q1, dvec2 Q2) {
    std::vector<double> b;
    lw::segment_crossings(P1, P2, Q1, Q2, b);
    return b;
}

TEST(SegmentIntersection, ProperCrossing) {
    // Q1Q2 crosses P1P2 at (2,0): beta = 2/4.
    const auto b = crossings({0, 0}, {4, 0}, {1, -1}, {3, 1});
    ASSERT_EQ(b.size(), 1u);
    EXPECT_DOUBLE_EQ(b[0], 0.5);
    // alpha = y1/(y1 - y2) = 1/4 of the way along Q1Q2 here.
    const auto c = crossings({0, 0}, {4, 4}, {0, 2}, {4, 2});
    ASSERT_EQ(c.size(), 1u);
    EXPECT_DOUBLE_EQ(c[0], 0.5);
}

TEST(SegmentIntersection, SameSideOrParallelIsNone) {
    EXPECT_TRUE(crossings({0, 0}, {4, 0}, {1, 1}, {3, 2}).empty());
    EXPECT_TRUE(crossings({0, 0}, {4, 0}, {0, 1}, {4, 1}).empty());
}

TEST(SegmentIntersection, CrossingOutsideP1P2IsNone) {
    EXPECT_TRUE(crossings({0, 0}, {4, 0}, {5, -1}, {5, 1}).empty());
    EXPECT_TRUE(crossings({0, 0}, {4, 0}, {-1, -1}, {-1, 1}).empty());
}

TEST(SegmentIntersection, TouchingAtAnEndpointY1OrY2Zero) {
    auto b = crossings({0, 0}, {4, 0}, {1, 0}, {1, 5});  // y1 = 0
    ASSERT_EQ(b.size(), 1u);
    EXPECT_DOUBLE_EQ(b[0], 0.25);
    b = crossings({0, 0}, {4, 0}, {3, -2}, {3, 0});  // y2 = 0
    ASSERT_EQ(b.size(), 1u);
    EXPECT_DOUBLE_EQ(b[0], 0.75);
    b = crossings({0, 0}, {4, 0}, {4, -1}, {4, 1});  // at P2 itself
    ASSERT_EQ(b.size(), 1u);
    EXPECT_DOUBLE_EQ(b[0], 1.0);
}

TEST(SegmentIntersection, CollinearOverlapGivesBothEnds) {
    auto b = crossings({0, 0}, {4, 0}, {1, 0}, {6, 0});
    ASSERT_EQ(b.size(), 2u);
    EXPECT_DOUBLE_EQ(b[0], 0.25);
    EXPECT_DOUBLE_EQ(b[1], 1.0);
    b = crossings({0, 0}, {4, 0}, {3, 0}, {2, 0});  // reversed, inside
    ASSERT_EQ(b.size(), 2u);
    EXPECT_DOUBLE_EQ(b[0], 0.5);
    EXPECT_DOUBLE_EQ(b[1], 0.75);
    EXPECT_TRUE(crossings({0, 0}, {4, 0}, {5, 0}, {6, 0}).empty());  // collinear, apart
}

TEST(SegmentIntersection, DegenerateP1EqualsP2IsNone) {
    EXPECT_TRUE(crossings({1, 1}, {1, 1}, {0, 0}, {2, 2}).empty());
}

TEST(RayTriangle, InsideWithBarycentricsSummingToOne) {
    // Q = (0,0,2) = 0.25 Q1 + 0.25 Q2 + 0.5 Q3.
    const lw::RayHit h = lw::ray_triangle({0, 0, 0}, {0, 0, 1}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2});
    EXPECT_TRUE(h.hit);
    EXPECT_DOUBLE_EQ(h.lambda, 2.0);
    EXPECT_NEAR(h.alpha1, 0.25, 1e-15);
    EXPECT_NEAR(h.alpha2, 0.25, 1e-15);
    EXPECT_NEAR(h.alpha3, 0.5, 1e-15);
    EXPECT_NEAR(h.alpha1 + h.alpha2 + h.alpha3, 1.0, 1e-15);
}

TEST(RayTriangle, NormalFacingTheOtherWayGivesTheSameAnswer) {
    const lw::RayHit a = lw::ray_triangle({0.2, -0.3, 0}, {0, 0, 1}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2});
    const lw::RayHit b = lw::ray_triangle({0.2, -0.3, 0}, {0, 0, 1}, {-1, -1, 2}, {0, 1, 2}, {1, -1, 2});
    EXPECT_TRUE(a.hit && b.hit);
    EXPECT_DOUBLE_EQ(a.lambda, b.lambda);
    EXPECT_NEAR(a.alpha2, b.alpha3, 1e-15);
    EXPECT_NEAR(a.alpha3, b.alpha2, 1e-15);
}

TEST(RayTriangle, OutsideOnEdgeParallelBehind) {
    EXPECT_FALSE(lw::ray_triangle({0, 0, 0}, {2, 0, 1}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2}).hit);  // outside
    const lw::RayHit e = lw::ray_triangle({0, -1, 0}, {0, 0, 1}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2});
    EXPECT_TRUE(e.hit);  // on the side Q1Q2: alpha3 = 0 counts as inside
    EXPECT_NEAR(e.alpha3, 0.0, 1e-15);
    EXPECT_FALSE(lw::ray_triangle({0, 0, 0}, {1, 0, 0}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2}).hit);  // parallel
    const lw::RayHit back = lw::ray_triangle({0, 0, 0}, {0, 0, 1}, {-1, -1, -2}, {1, -1, -2}, {0, 1, -2});
    EXPECT_LT(back.lambda, 0.0);  // behind the origin: a negative lambda, which visibility rejects
}

TEST(SegmentPierce, ThroughTheMiddle) {
    EXPECT_DOUBLE_EQ(lw::segment_pierce({0, 0, 0}, {0, 0, 4}, {-1, -1, 1}, {1, -1, 1}, {0, 1, 1}), 0.25);
    EXPECT_LT(lw::segment_pierce({0, 0, 0}, {0, 0, 0.5}, {-1, -1, 1}, {1, -1, 1}, {0, 1, 1}), 0.0);
}

}  // namespace
