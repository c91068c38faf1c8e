// The default head's nose and brows as a camera in front of it sees their relief: the nose
// narrow and soft at its root between the eyes, widening to the lobule at its tip, its dorsum
// rounded in section (a prism's sharp ridge and flat sides read as a mask's); and the brow
// ridge rounding softly into the orbit and into the nose root, no ledge under the brows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

class NoseAndBrow : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        skin_ = new ObjSkin(read_obj_skin(default_head_dir() / "skin.obj"));
        front_ = new std::vector<std::size_t>(
            triangles_near(skin_->positions, skin_->triangles, [](const glm::dvec3& p) {
                return std::abs(p.x) < 45 && p.y > -60 && p.y < 40 && p.z > 60;
            }));
    }
    static void TearDownTestSuite() {
        delete skin_;
        delete front_;
    }

    // How far forward the skin is at (x, y), seen along a ray from straight in front.
    static double front_z(double x, double y) {
        const auto hit = nearest_hit_among(skin_->positions, skin_->triangles, *front_,
                                           {x, y, 200.0}, {0, 0, -1});
        EXPECT_TRUE(hit) << "no skin at (" << x << ", " << y << ")";
        return hit ? 200.0 - hit->t : 0.0;
    }

    // The nose's width at height y where its section has fallen `drop` mm from the ridge.
    static double nose_width(double y, double drop) {
        const double ridge = front_z(0.0, y);
        double x = 0;
        while (x < 30 && front_z(x, y) > ridge - drop) x += 0.25;
        return 2 * x;
    }

    // Radius of the dorsum's section at its top: from the fall over 3 mm each side.
    static double dorsum_radius(double y) {
        constexpr double kX = 3.0;
        const double fall = front_z(0.0, y) - 0.5 * (front_z(kX, y) + front_z(-kX, y));
        return kX * kX / (2.0 * std::max(fall, 1e-6));
    }

    // The sharpest bend, in degrees, of the skin's vertical profile at x between heights y0
    // (above) and y1: the turn between its 2 mm chords 4 mm apart (finer, it follows the
    // mesh's facets).
    static double sharpest_bend(double x, double y0, double y1) {
        constexpr double kStep = 2.0, kSpan = 4.0;
        std::vector<double> angle;  // of each 1 mm segment, going down
        double prev = front_z(x, y0);
        for (double y = y0 - kStep; y >= y1 - 1e-9; y -= kStep) {
            const double z = front_z(x, y);
            angle.push_back(std::atan2(z - prev, kStep) * 180.0 / M_PI);
            prev = z;
        }
        double sharpest = 0;
        const auto span = static_cast<std::size_t>(kSpan / kStep);
        for (std::size_t i = 0; i + span < angle.size(); ++i)
            sharpest = std::max(sharpest, std::abs(angle[i + span] - angle[i]));
        return sharpest;
    }

    static ObjSkin* skin_;
    static std::vector<std::size_t>* front_;
};
ObjSkin* NoseAndBrow::skin_ = nullptr;
std::vector<std::size_t>* NoseAndBrow::front_ = nullptr;

// The nose widens from its root between the eyes to the lobule over the nostrils: 2 mm
// below its ridge it is under 10 mm wide at the root and at least 1.5 times that at the
// lobule, and it broadens all the way down (it was 10 mm at the root, narrowed to 7 down the
// bridge and only widened at the tip, a prism of constant width).
TEST_F(NoseAndBrow, TheNoseWidensFromRootToLobule) {
    const double root = nose_width(-4, 2.0), lobule = nose_width(-42, 2.0);
    EXPECT_LT(root, 10.0);
    EXPECT_GT(lobule, 1.5 * root) << "root " << root << " mm, lobule " << lobule << " mm";
    double above = nose_width(-4, 2.0);
    for (double y = -10; y >= -42; y -= 8) {
        const double w = nose_width(y, 2.0);
        EXPECT_GE(w, above) << "the nose narrows towards y = " << y;
        above = w;
    }
}

// The dorsum is rounded in section: over its length its top is at least 4.5 mm in radius
// (it was 2.8-4.4 mm down the bridge, a ridge the light drew as a line).
TEST_F(NoseAndBrow, TheDorsumIsRoundInSection) {
    for (double y = -4; y >= -30; y -= 2) EXPECT_GT(dorsum_radius(y), 4.5) << "at y = " << y;
}

// Between the eyes the nose root stands out of the band under the brows: at the height of
// the upper lids' crease it is at least 2 mm in front of the skin 8 mm beside it (1.2-1.4 mm, as
// it was, and the band ran across at one depth, a ledge from brow to brow), and the
// brow ridge rounds into the orbit and the nose root without an edge: no profile from the
// forehead down to the upper lids turns more than 13 degrees in any 4 mm (over the middle of
// the orbit it turned 15; 22 mm out the skin falls into the inner canthus, which the lids
// shape, and is left out).
TEST_F(NoseAndBrow, TheBrowRoundsIntoOrbitAndNoseRoot) {
    for (double y : {4.0, 6.0, 8.0})
        EXPECT_GT(front_z(0, y) - 0.5 * (front_z(8, y) + front_z(-8, y)), 2.0) << "at y = " << y;
    for (double x : {0.0, 5.0, 10.0, 15.0, 29.0, 36.0, 44.0})
        EXPECT_LT(sharpest_bend(x, 30, 12), 13.0) << "at x = " << x;
}

// Under the nose the philtrum shows: 10-16 mm above the lip line (which is 70 mm under the
// eyes) the columns 4-5 mm each side of the midline stand at least 0.3 mm in front of the
// groove between them (at most 0.1 mm, as they were, the upper lip read as a plain slope).
TEST_F(NoseAndBrow, ThePhiltrumHasColumnsAndAGroove) {
    for (double y : {-60.0, -57.0, -54.0}) {
        const double column = std::max(front_z(4.0, y), front_z(4.8, y));
        EXPECT_GT(column - front_z(0, y), 0.3) << "at y = " << y;
    }
}

}  // namespace
}  // namespace yuz::test
