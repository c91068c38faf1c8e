// The default head's midface and chin as a camera in front of it sees their relief: each side
// of the nose's bridge rolls into the cheek over a broad concave foot instead of meeting it in
// a sharp corner (which the light drew as a dark line down each side of the nose), under each
// eye the lid meets the cheek in a soft hollow, the lid-cheek junction, instead of running on
// into it as one smooth slope (a mannequin's cheek), and the chin is broad across its front,
// not the point of a V.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

class Midface : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        front_ = new SkinFront([](const glm::dvec3& p) {
            return std::abs(p.x) < 50 && p.y > -110 && p.y < 10 && p.z > 60;
        });
    }
    static void TearDownTestSuite() { delete front_; }

    // How far forward the skin is at (x, y), seen along a ray from straight in front.
    static double front_z(double x, double y) { return front_->front_z(x, y); }

    static SkinFront* front_;
};
SkinFront* Midface::front_ = nullptr;

// Down the bridge, 10-26 mm under the eyes, the nose's section turns from its sidewall into
// the cheek gradually: going out along the row from 3 mm off the midline to 20 mm, no two
// 2 mm chords 2 mm apart turn towards the face by more than 30 degrees (the sidewall met the
// cheek in a corner that turned up to 63 degrees within those 4 mm: a flat wall on a flat
// cheek and a dark line between them).
TEST_F(Midface, TheNosesSidewallsRollIntoTheCheeks) {
    constexpr double kChord = 2.0;
    for (double y = -10; y >= -26; y -= 4)
        for (double s : {1.0, -1.0}) {
            std::vector<double> slope;  // degrees, of each chord going out
            for (double x = 3; x + kChord <= 20 + 1e-9; x += kChord)
                slope.push_back(std::atan2(front_z(s * (x + kChord), y) - front_z(s * x, y),
                                           kChord) *
                                180.0 / M_PI);
            double sharpest = 0;
            for (std::size_t i = 0; i + 1 < slope.size(); ++i)
                sharpest = std::max(sharpest, slope[i + 1] - slope[i]);
            std::printf("y %.0f, side %+.0f: the sidewall turns at most %.1f degrees into the "
                        "cheek between 2 mm chords\n",
                        y, s, sharpest);
            EXPECT_LT(sharpest, 30.0) << "at y = " << y << ", side " << s;
        }
}

// Under each eye the lower lid meets the cheek in a soft hollow: down the columns 24-30 mm off
// the midline (about under the iris's inner half), between the lid 8 mm under the eye's centre
// and the cheek 22 mm under it, the skin dips at least 0.5 mm behind the straight line from
// one to the other, and no more than 2 mm (a hollow, not a trench). (Before, it lay at most
// 0.9 mm behind that line, in places in front of it: the lid ran on into the cheek as one
// smooth slope.)
TEST_F(Midface, TheLidMeetsTheCheekInAHollow) {
    constexpr double kLid = -8.0, kCheek = -22.0;
    for (double x : {27.0, 30.0, 33.0})
        for (double s : {1.0, -1.0}) {
            const double lid = front_z(s * x, kLid), cheek = front_z(s * x, kCheek);
            double deepest = -1e9, at = 0;
            for (double y = kLid - 1; y >= kCheek + 1; y -= 0.5) {
                const double chord = lid + (cheek - lid) * (y - kLid) / (kCheek - kLid);
                if (const double d = chord - front_z(s * x, y); d > deepest) deepest = d, at = y;
            }
            std::printf("x %+.0f: the lid-cheek junction %.2f mm behind the chord, at y %.1f\n",
                        s * x, deepest, at);
            EXPECT_GT(deepest, 0.5) << "at x = " << s * x;
            EXPECT_LT(deepest, 2.0) << "at x = " << s * x;
        }
}

// The chin is broad across its front: on rows 28-34 mm under the lip line (which is 70 mm under
// the eyes), 20 mm off the midline the skin lies less than 9 mm behind the chin's middle (it
// lay 9.2-10.4 mm behind it: the chin a narrow cone, and from the front the lower face ended
// in a V).
TEST_F(Midface, TheChinIsBroadAcrossItsFront) {
    for (double y : {-98.0, -101.0, -104.0})
        for (double s : {1.0, -1.0}) {
            const double behind = front_z(0, y) - front_z(s * 20, y);
            std::printf("y %.0f: 20 mm out the chin lies %.2f mm behind its middle\n", y, behind);
            EXPECT_LT(behind, 9.0) << "at (" << s * 20 << ", " << y << ")";
        }
}

}  // namespace
}  // namespace yuz::test
