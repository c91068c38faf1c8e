// The default head's midline profile, measured on the skin as a camera beside it sees the
// outline (HEAD-NOTES "Profile" and "Proportions"): the forehead slopes back from the
// glabella, the nasion sits well behind it, the nose stands out of the face to a tip.
// (The first cut had a near-vertical forehead, a nasion 7 mm behind the glabella and a nose
// whose tip was clipped flat 13 mm in front of the subnasale: a mannequin's profile.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

struct Point {
    double y, z;  // mm: up, out of the face
};

class Profile : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        skin_ = new ObjSkin(read_obj_skin(default_head_dir() / "skin.obj"));
        near_midline_ = new std::vector<std::size_t>(
            triangles_near(skin_->positions, skin_->triangles,
                           [](const glm::dvec3& p) { return std::abs(p.x) < 10 && p.z > 20; }));
    }
    static void TearDownTestSuite() {
        delete skin_;
        delete near_midline_;
    }

    // How far forward the skin is at (x, y), along a ray from straight in front.
    static double front_z(double x, double y) {
        return front_z_among(skin_->positions, skin_->triangles, *near_midline_, x, y);
    }
    // The outline seen from the side: the frontmost skin within 6 mm of the midline (the
    // nose's tip is its two domes, either side of it). A ray through the rest gap between the
    // lips meets no skin and has no say (the line between them rises a few millimetres out,
    // 0.4 mm over the midline's at 6 mm, so near it some rays of the band pass through).
    static double outline_z(double y) {
        double z = -1e9;
        for (double x = 0; x <= 6.0; x += 1.0) {
            const auto hit = nearest_hit_among(skin_->positions, skin_->triangles, *near_midline_,
                                               {x, y, 200.0}, {0, 0, -1});
            if (hit) z = std::max(z, 200.0 - hit->t);
        }
        EXPECT_GT(z, -1e9) << "no skin within 6 mm of the midline at y = " << y;
        return z;
    }
    // The outline's frontmost (sign +1) or deepest (-1) point between heights y0 > y1.
    static Point extreme(double y0, double y1, int sign) {
        Point best{y0, outline_z(y0)};
        for (double y = y0; y >= y1; y -= 0.25) {
            const double z = outline_z(y);
            if (sign * (z - best.z) > 0) best = {y, z};
        }
        return best;
    }
    // Height of the skin's underside at depth z on the midline, from a ray going up.
    static double underside_y(double z) {
        const auto hit = nearest_hit_among(skin_->positions, skin_->triangles, *near_midline_,
                                           {0.0, -200.0, z}, {0, 1, 0});
        EXPECT_TRUE(hit) << "no skin over z = " << z;
        return hit ? -200.0 + hit->t : 0.0;
    }

    static Point glabella() { return extreme(45, 8, +1); }
    static Point nasion() { return extreme(glabella().y, -12, -1); }
    static Point pronasale() { return extreme(-25, -55, +1); }
    static Point subnasale() { return extreme(pronasale().y, -60, -1); }

    static ObjSkin* skin_;
    static std::vector<std::size_t>* near_midline_;
};
ObjSkin* Profile::skin_ = nullptr;
std::vector<std::size_t>* Profile::near_midline_ = nullptr;

double distance(Point a, Point b) {
    return std::hypot(a.y - b.y, a.z - b.z);
}

// The nasion lies 10-15 mm behind the glabella (HEAD-NOTES; it was 7.0), and above the
// glabella the forehead slopes back: 35 mm higher it is at least 7 mm farther back (about 11
// degrees; it was 5.8, nearly upright).
TEST_F(Profile, TheForeheadSlopesBackFromADeepNasion) {
    const Point g = glabella(), n = nasion();
    const double forehead = outline_z(g.y + 35);
    std::printf(
        "glabella (%.1f, %.1f), nasion (%.1f, %.1f): %.1f mm behind; forehead %.1f mm "
        "back 35 mm up\n",
        g.y, g.z, n.y, n.z, g.z - n.z, g.z - forehead);
    EXPECT_GT(g.z - n.z, 10.0);
    EXPECT_LT(g.z - n.z, 15.0);
    EXPECT_GT(g.z - forehead, 7.0);
}

// The nose is 45-55 mm long from the nasion to the tip and its tip stands about 20 mm out of
// the face, from the subnasale (HEAD-NOTES; it was 43.6 and 16.6, with the tip clipped flat 12.6 mm
// in front of the subnasale).
TEST_F(Profile, TheNoseStandsOutToATip) {
    const Point n = nasion(), prn = pronasale(), sn = subnasale();
    std::printf("nasion to tip %.1f mm, subnasale to tip %.1f mm (%.1f forward)\n",
                distance(n, prn), distance(sn, prn), prn.z - sn.z);
    EXPECT_GT(distance(n, prn), 45.0);
    EXPECT_LT(distance(n, prn), 55.0);
    EXPECT_GT(distance(sn, prn), 18.0);
    EXPECT_LT(distance(sn, prn), 23.0);
    EXPECT_GT(prn.z - sn.z, 15.0);
}

// The lips lie just behind Ricketts' E-line, from the nose's tip to the chin's front: the
// upper lip's most prominent point about 4 mm behind it, the lower lip's about 2 (HEAD-NOTES:
// a few mm; the lower one nearer); and the chin (pogonion) stands at most 6 mm behind the
// glabella. (The lips were 6.7 and 5.5 mm behind the line and the chin 12.3 mm behind the
// glabella: a receding lower face, a mannequin's weak chin in profile; now 3.3, 2.4 and 5.3.)
TEST_F(Profile, TheLipsAndChinComeUpToTheNoseAndForehead) {
    const Point g = glabella(), prn = pronasale(), sn = subnasale();
    const Point pog = extreme(-90, -112, +1);
    // Millimetres behind the line from the pronasale to the pogonion (negative: in front).
    const double ly = pog.y - prn.y, lz = pog.z - prn.z, len = std::hypot(ly, lz);
    const auto behind = [&](double y) {
        return ((y - prn.y) * lz - (outline_z(y) - prn.z) * ly) / len * (ly < 0 ? -1 : 1);
    };
    // Each lip's most prominent point: the least far behind the line over its height.
    const auto nearest = [&](double y0, double y1) {
        double best = 1e9;
        for (double y = y0; y >= y1; y -= 0.25) best = std::min(best, behind(y));
        return best;
    };
    const double stomion = default_head().stomion.value().y;  // the lip line (generator)
    const double upper = nearest(sn.y - 2, stomion + 0.5), lower = nearest(stomion - 0.5, -88);
    std::printf(
        "E-line from (%.1f, %.1f) to pogonion (%.1f, %.1f): upper lip %.1f mm behind, lower "
        "lip %.1f mm; chin %.1f mm behind the glabella (%.1f, %.1f)\n",
        prn.y, prn.z, pog.y, pog.z, upper, lower, g.z - pog.z, g.y, g.z);
    EXPECT_GT(upper, 2.0);
    EXPECT_LT(upper, 5.0);
    EXPECT_GT(lower, 1.0);
    EXPECT_LT(lower, 4.0);
    EXPECT_LT(lower, upper) << "the lower lip lies nearer the line than the upper";
    EXPECT_GT(g.z - pog.z, 0.0);
    EXPECT_LT(g.z - pog.z, 6.0);
}

// Under the chin the skin falls back towards the throat and the neck's front leans back from
// it down to the collar, so the under-chin line and the front of the neck meet at a
// cervicomental angle of 105-120 degrees (the under-chin was level and the neck's front leaned
// forward from the throat, 80 degrees: a mannequin's jaw on a column). The under-chin line runs
// through the underside 72 and 52 mm in front of the ear canals, the neck's through its front
// 140 and 170 mm under the eyes.
TEST_F(Profile, TheThroatMeetsTheUnderChinAtAnOpenAngle) {
    const double chin_y = underside_y(72), throat_y = underside_y(52);
    const double upper_neck = front_z(0, -140), lower_neck = front_z(0, -170);
    const double under_chin = std::atan2(chin_y - throat_y, 72.0 - 52.0);
    const double neck = std::atan2(-170.0 + 140.0, lower_neck - upper_neck);
    const double angle = (under_chin - neck) * 180.0 / M_PI;
    std::printf("under-chin %.1f to %.1f mm, neck front %.1f to %.1f mm: %.1f degrees\n", chin_y,
                throat_y, upper_neck, lower_neck, angle);
    EXPECT_GT(angle, 105.0);
    EXPECT_LT(angle, 120.0);
}

// A modest Adam's apple: on the front of the throat, 146 mm under the eyes, the skin stands
// at least 1 mm in front of the chord from 130 to 165 mm under them (it fell 1.3 mm behind
// it: the front of the neck was a plain, slightly hollow column).
TEST_F(Profile, TheThroatHasAnAdamsApple) {
    const double top = front_z(0, -130), bottom = front_z(0, -165);
    const double chord = top + (bottom - top) * (146.0 - 130.0) / (165.0 - 130.0);
    const double apple = front_z(0, -146) - chord;
    std::printf("Adam's apple %.1f mm in front of the neck's chord\n", apple);
    EXPECT_GT(apple, 1.0);
    EXPECT_LT(apple, 5.0);
}

}  // namespace
}  // namespace yuz::test
