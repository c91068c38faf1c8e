#include "timeline/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace yuz {

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST(Interpolation, ThesisInbetweenTimesAreTheFormulasOf762) {
    const int n = 4;
    for (int j = 1; j <= n; ++j) {
        const double theta = j * kPi / (2 * (n + 1));
        EXPECT_DOUBLE_EQ(thesis_inbetween_time(Interpolation::Cosine, j, n), 1 - std::cos(theta));
        EXPECT_DOUBLE_EQ(thesis_inbetween_time(Interpolation::Sine, j, n), std::sin(theta));
        EXPECT_DOUBLE_EQ(thesis_inbetween_time(Interpolation::Linear, j, n),
                         static_cast<double>(j) / (n + 1));
    }
}

TEST(Interpolation, PoseFractionInvertsTheThesisSchedule) {
    // At the thesis's time of the j-th inbetween, the pose is j/(n+1) of the way.
    for (Interpolation s : {Interpolation::Cosine, Interpolation::Sine, Interpolation::Linear})
        for (int n : {1, 2, 5, 11})
            for (int j = 1; j <= n; ++j)
                EXPECT_NEAR(pose_fraction(s, thesis_inbetween_time(s, j, n)),
                            static_cast<double>(j) / (n + 1), 1e-12)
                    << interpolation_name(s) << " j=" << j << " n=" << n;
}

TEST(Interpolation, KnownValuesAndEnds) {
    EXPECT_NEAR(pose_fraction(Interpolation::Cosine, 0.5), 2.0 / 3.0, 1e-12);  // acos(1/2) = pi/3
    EXPECT_NEAR(pose_fraction(Interpolation::Sine, 0.5), 1.0 / 3.0, 1e-12);    // asin(1/2) = pi/6
    EXPECT_EQ(pose_fraction(Interpolation::Linear, 0.25), 0.25);
    for (Interpolation s : {Interpolation::Cosine, Interpolation::Sine, Interpolation::Linear}) {
        EXPECT_DOUBLE_EQ(pose_fraction(s, 0), 0);
        EXPECT_DOUBLE_EQ(pose_fraction(s, 1), 1);
        EXPECT_DOUBLE_EQ(pose_fraction(s, -1), 0);
        EXPECT_DOUBLE_EQ(pose_fraction(s, 2), 1);
    }
    // cosine ("acceleration" in the thesis's time placement) moves the pose fast at first
    EXPECT_GT(pose_fraction(Interpolation::Cosine, 0.1), 0.1);
    EXPECT_LT(pose_fraction(Interpolation::Sine, 0.1), 0.1);
}

}  // namespace yuz
