#include <gtest/gtest.h>

#include <cmath>

#include "core/monotone_cubic.h"

namespace yuz {
namespace {

// Unevenly spaced landmarks with a plateau and a peak, as profiles have.
const MonotoneCubic& profile() {
    static const MonotoneCubic c({{0.0, 0.0}, {1.0, 4.0}, {1.5, 4.0}, {6.0, 9.0}, {6.5, 2.0}});
    return c;
}

TEST(MonotoneCubic, PassesThroughItsPointsAndIsFlatBeyondTheEnds) {
    EXPECT_DOUBLE_EQ(profile()(0.0), 0.0);
    EXPECT_DOUBLE_EQ(profile()(1.5), 4.0);
    EXPECT_DOUBLE_EQ(profile()(6.0), 9.0);
    EXPECT_DOUBLE_EQ(profile()(-3.0), 0.0);
    EXPECT_DOUBLE_EQ(profile()(10.0), 2.0);
}

TEST(MonotoneCubic, NeverOvershootsBetweenNeighbours) {
    // Between two points the curve stays within their values: a plateau stays flat, a peak
    // is not exceeded, a rise on a long stretch after a short one does not bulge past it.
    const double xs[] = {0.0, 1.0, 1.5, 6.0, 6.5};
    const double ys[] = {0.0, 4.0, 4.0, 9.0, 2.0};
    for (int i = 0; i < 4; ++i) {
        const double lo = std::min(ys[i], ys[i + 1]), hi = std::max(ys[i], ys[i + 1]);
        for (int j = 1; j < 100; ++j) {
            const double x = xs[i] + (xs[i + 1] - xs[i]) * j / 100.0;
            ASSERT_GE(profile()(x), lo - 1e-12) << "x " << x;
            ASSERT_LE(profile()(x), hi + 1e-12) << "x " << x;
        }
    }
}

TEST(MonotoneCubic, HasNoCreaseAtItsPoints) {
    // The slope just before each inner point equals the slope just after it.
    for (double x : {1.0, 1.5, 6.0}) {
        const double h = 1e-6;
        const double before = (profile()(x) - profile()(x - h)) / h;
        const double after = (profile()(x + h) - profile()(x)) / h;
        EXPECT_NEAR(before, after, 1e-4) << "x " << x;
    }
}

TEST(MonotoneCubic, TakesPointsInAnyOrder) {
    const MonotoneCubic shuffled({{6.5, 2.0}, {1.0, 4.0}, {0.0, 0.0}, {6.0, 9.0}, {1.5, 4.0}});
    for (double x = -1; x < 8; x += 0.37) EXPECT_DOUBLE_EQ(shuffled(x), profile()(x));
}

}  // namespace
}  // namespace yuz
