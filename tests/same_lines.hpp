// A check the tests share: two drawings (the fast path and --brute, say)
// with the same lines, in the same order, point for point.
#pragma once

#include <gtest/gtest.h>

#include "linework/linework.hpp"

namespace lwtest {

inline void expect_same_lines(const lw::Drawing& a, const lw::Drawing& b) {
    ASSERT_EQ(a.lines.size(), b.lines.size());
    for (size_t i = 0; i < a.lines.size(); ++i) {
        EXPECT_EQ(a.lines[i].points, b.lines[i].points) << "line " << i;
        EXPECT_EQ(a.lines[i].visible, b.lines[i].visible) << "line " << i;
    }
}

}  // namespace lwtest
