// The default head's closed lips from the front: the line between them is a shallow gull's
// wing (lower in the middle, under the upper lip's tubercle, rising a few millimetres out and
// falling again towards the corners), not a straight slot; and the upper lip's vermilion
// border carries the white roll, a ridge of skin standing proud along it that catches a thin
// line of light and draws the lip's outline crisply.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

constexpr double kStomion = -70.0;  // the generator's line between the lips at the midline

class LipLine : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        front_ = new SkinFront([](const glm::dvec3& p) {
            return std::abs(p.x) < 30 && p.y > -85 && p.y < -55 && p.z > 60;
        });
    }
    static void TearDownTestSuite() { delete front_; }

    // What a ray from straight in front meets first at (x, y), if anything near the lips.
    static std::optional<TriangleHit> hit(double x, double y) { return front_->hit(x, y); }
    static double front_z(double x, double y) {
        const auto h = hit(x, y);
        return h ? 200.0 - h->t : -1e9;
    }

    // The line between the lips at x as the front view draws it: the middle of the rows, 0.05
    // mm apart within 2.5 mm of the midline's line, where the skin lies deepest (a ray through
    // the rest gap, which meets the mouth's inside or nothing, counts as deepest).
    static double crease_y(double x) {
        std::vector<std::pair<double, double>> rows;
        for (double y = kStomion - 2.5; y <= kStomion + 2.5; y += 0.05)
            rows.emplace_back(y, front_z(x, y));
        double deepest = 1e9;
        for (const auto& [y, z] : rows) deepest = std::min(deepest, z);
        double sum = 0;
        int n = 0;
        for (const auto& [y, z] : rows)
            if (z < deepest + 0.02) sum += y, ++n;
        return sum / n;
    }

    // The upper lip's vermilion border at x: the highest row, 0.05 mm apart, seen as lips.
    static double upper_border_y(double x) {
        double top = kStomion;
        for (double y = kStomion + 1; y < kStomion + 12; y += 0.05) {
            const auto h = hit(x, y);
            if (h && front_->skin.materials[h->triangle] == "lips") top = y;
        }
        return top;
    }

    // How far the skin at the border stands proud of the profile's chord between the points
    // 1.6 mm above and below it: the most, within 0.6 mm of the border, that the profile (y,
    // z) lies in front of that chord, measured across it.
    static double roll_height(double x) {
        const double yb = upper_border_y(x);
        const glm::dvec2 a{yb - 1.6, front_z(x, yb - 1.6)}, b{yb + 1.6, front_z(x, yb + 1.6)};
        const glm::dvec2 along = glm::normalize(b - a);
        const glm::dvec2 out{-along.y, along.x};  // towards +z for a profile rising in y
        double most = -1e9;
        for (double y = yb - 0.6; y <= yb + 0.6; y += 0.05) {
            const glm::dvec2 p{y, front_z(x, y)};
            most = std::max(most, glm::dot(p - a, out) * (out.y > 0 ? 1 : -1));
        }
        return most;
    }

    static SkinFront* front_;
};
SkinFront* LipLine::front_ = nullptr;

// Real closed lips meet in a line that dips a little in the middle under the tubercle and rises
// a few millimetres out (by about half a millimetre), then falls to the corners; the old head's
// line was highest in the middle and fell smoothly to them (7 mm out it lay 0.05 mm below the
// middle): from the front, a straight slot. Now 7 mm out it lies 0.43 mm over the middle.
TEST_F(LipLine, TheLineBetweenTheLipsDipsInTheMiddle) {
    const double middle = crease_y(0.0);
    const double out = 0.5 * (crease_y(7.0) + crease_y(-7.0));
    const double towards_corner = 0.5 * (crease_y(20.0) + crease_y(-20.0));
    std::printf(
        "the line between the lips: %.2f mm at the midline, %.2f 7 mm out, %.2f 20 mm out\n",
        middle, out, towards_corner);
    EXPECT_GT(out - middle, 0.3) << "the middle dips under the tubercle";
    EXPECT_LT(out - middle, 1.0) << "a gentle wing, not a notch";
    EXPECT_LT(towards_corner, out - 0.3) << "the line falls again towards the corners";
}

// Along the upper lip, 2 to 12 mm off the midline, the border's skin stands at least 0.2 mm
// proud of the profile's chord across it (the old head's 0.06-0.15 mm, the border a soft change
// of slope, is what the lip's curve gives without a roll; now 0.26-0.39).
TEST_F(LipLine, TheUpperLipsBorderCarriesAWhiteRoll) {
    for (double x : {2.0, 4.0, 6.0, 9.0, 12.0, -6.0}) {
        const double h = roll_height(x);
        std::printf("%5.1f mm out the upper lip's border stands %.2f mm proud (border at %.2f)\n",
                    x, h, upper_border_y(x));
        EXPECT_GT(h, 0.2) << "at x = " << x;
        EXPECT_LT(h, 0.6) << "at x = " << x << ": a ridge, not a welt";
    }
}

}  // namespace
}  // namespace yuz::test
