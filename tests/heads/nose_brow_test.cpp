// The default head's nose and brows as a camera in front of it sees their relief: the nose
// narrow and soft at its root between the eyes, widening to the lobule at its tip, its dorsum
// rounded in section (a prism's sharp ridge and flat sides read as a mask's); and the brow
// ridge rounding softly into the orbit and into the nose root, no ledge under the brows; at the
// tip's base the alae bulge out beside it, each ringed by the alar crease.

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
        front_ = new SkinFront([](const glm::dvec3& p) {
            return std::abs(p.x) < 45 && p.y > -60 && p.y < 40 && p.z > 60;
        });
    }
    static void TearDownTestSuite() { delete front_; }

    // How far forward the skin is at (x, y), seen along a ray from straight in front.
    static double front_z(double x, double y) { return front_->front_z(x, y); }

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

    struct Sample {
        double at, z;  // mm: where along the row or column, and how far forward
    };
    // The frontmost skin on row y for x from x0 to x1 (either way).
    static Sample frontmost_on_row(double y, double x0, double x1) {
        const double step = x1 > x0 ? 0.25 : -0.25;
        Sample best{x0, front_z(x0, y)};
        for (double x = x0; (x1 - x) * step >= 0; x += step)
            if (const double z = front_z(x, y); z > best.z) best = {x, z};
        return best;
    }
    // Going along row y from x0 towards x1, the deepest skin before it rises again by more
    // than 0.15 mm, past the mesh's facets (x1 if it falls all the way).
    static Sample first_hollow_on_row(double y, double x0, double x1) {
        const double step = x1 > x0 ? 0.25 : -0.25;
        Sample deepest{x0, front_z(x0, y)};
        for (double x = x0 + step; (x1 - x) * step >= 0; x += step) {
            const double z = front_z(x, y);
            if (z > deepest.z + 0.15) break;
            if (z < deepest.z) deepest = {x, z};
        }
        return deepest;
    }
    // The same down the column at x, from height y0 to y1.
    static Sample extreme_on_column(double x, double y0, double y1, int sign) {
        Sample best{y0, front_z(x, y0)};
        for (double y = y0; y >= y1; y -= 0.25) {
            const double z = front_z(x, y);
            if (sign * (z - best.z) > 0) best = {y, z};
        }
        return best;
    }

    static SkinFront* front_;
    static const ObjSkin& skin() { return front_->skin; }
};
SkinFront* NoseAndBrow::front_ = nullptr;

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

// Over the lobule the nose is round across, not a ridge between two walls: 36-38 mm under the
// eyes, 4 mm either side of the midline it stands within 0.6 mm of its ridge (1.0 mm at 36,
// as it was, where the bridge's narrow section ran on down to the tip: a wedge from the front).
TEST_F(NoseAndBrow, TheLobuleIsRoundAcross) {
    for (double y : {-36.0, -38.0}) {
        const double ridge = front_z(0, y);
        for (double x : {4.0, -4.0})
            EXPECT_LT(ridge - front_z(x, y), 0.6) << "at (" << x << ", " << y << ")";
    }
}

// The upper lip's vermilion border is a Cupid's bow: under the philtrum's groove it dips at
// least 0.85 mm below its peaks 4-7 mm each side (it dipped 0.7 mm in a notch 2 mm wide, and
// the lip's relief ran straight across under it: a plain arc seen from the front).
TEST_F(NoseAndBrow, TheUpperLipsBorderIsACupidsBow) {
    const auto top_of_lips = [](double x0, double x1) {  // highest lips vertex over |x| in range
        double top = -1e9;
        for (std::size_t t = 0; t < skin().triangles.size(); ++t) {
            if (skin().materials[t] != "lips") continue;
            for (std::uint32_t v : skin().triangles[t]) {
                const glm::dvec3& p = skin().positions[v];
                if (std::abs(p.x) >= x0 && std::abs(p.x) <= x1 && p.y > -70 && p.z > 80)
                    top = std::max(top, p.y);
            }
        }
        return top;
    };
    const double middle = top_of_lips(0.0, 0.5), peaks = top_of_lips(4.0, 7.0);
    std::printf("vermilion border %.2f mm over the eyes' height at the midline, %.2f at the peaks\n",
                middle, peaks);
    EXPECT_GT(peaks - middle, 0.85);
}

// Across, the lips round back from their middle towards the corners: 15 mm out the upper
// lip's front, on the row 4 mm over the lip line, lies at least 6 mm behind its middle and the
// lower lip's, 5 mm under it, at least 7 mm (5.5 and 6.1, as they were, where the lips' relief
// ran along the dental arch at one height: a flat strip seen from three-quarters).
TEST_F(NoseAndBrow, TheLipsRoundBackFromTheirMiddle) {
    const auto lips = triangles_near(skin().positions, skin().triangles, [](const glm::dvec3& p) {
        return std::abs(p.x) < 30 && p.y > -85 && p.y < -60 && p.z > 80;
    });
    const auto lip_z = [&](double x, double y) {
        return front_z_among(skin().positions, skin().triangles, lips, x, y);
    };
    for (double x : {15.0, -15.0}) {
        const double upper = lip_z(0, -66) - lip_z(x, -66), lower = lip_z(0, -75) - lip_z(x, -75);
        std::printf("15 mm out the upper lip lies %.2f mm behind its middle, the lower %.2f\n",
                    upper, lower);
        EXPECT_GT(upper, 6.0) << "at x = " << x;
        EXPECT_GT(lower, 7.0) << "at x = " << x;
    }
}

// From the front each ala bulges out beside the tip's base inside a crease that parts it from
// the cheek: on rows through its middle (44-46 mm under the eyes), going out from its crest
// the skin falls at least 3 mm into the crease and the cheek beyond rises at least 0.4 mm out of
// it; the creases are 32-36 mm apart, about the inner canthi's distance (HEAD-NOTES' alar
// width). Over the ala's top the crease curves up round it: down the columns 14-16 mm out, the
// skin dips at least 0.4 mm below the nose's side above it, then rises at least 2.5 mm onto the
// ala. (The ala was a shelf on a plain slope, falling all the way from the tip to the cheek
// and rising all the way from the nose's side: the nose read as a wedge.)
TEST_F(NoseAndBrow, TheAlaeBulgeInsideTheirCreases) {
    for (double y : {-44.0, -45.0, -46.0}) {
        double crease_x[2];
        for (int side : {0, 1}) {
            const double s = side ? -1.0 : 1.0;
            const Sample crest = frontmost_on_row(y, s * 12, s * 15);
            const Sample crease = first_hollow_on_row(y, crest.at, s * 24);
            const Sample cheek = frontmost_on_row(y, crease.at, crease.at + s * 4);
            std::printf("y %.0f: ala %.1f mm at x %.1f, crease %.1f at %.1f, cheek %.1f\n", y,
                        crest.z, crest.at, crease.z, crease.at, cheek.z);
            EXPECT_GT(crest.z - crease.z, 3.0) << "at y = " << y;
            EXPECT_GT(cheek.z - crease.z, 0.4) << "no crease beside the ala at y = " << y;
            crease_x[side] = crease.at;
        }
        const double alar_width = crease_x[0] - crease_x[1];
        EXPECT_GT(alar_width, 32.0) << "at y = " << y;
        EXPECT_LT(alar_width, 36.0) << "at y = " << y;
    }
    for (double x : {14.0, 15.0, 16.0}) {
        const double side = front_z(x, -36);
        const Sample crease = extreme_on_column(x, -36, -46, -1);
        const Sample ala = extreme_on_column(x, crease.at, -49, +1);
        std::printf("x %.0f: side %.1f mm, crease %.1f at y %.1f, ala %.1f at y %.1f\n", x, side,
                    crease.z, crease.at, ala.z, ala.at);
        EXPECT_GT(side - crease.z, 0.4) << "no crease over the ala at x = " << x;
        EXPECT_GT(ala.z - crease.z, 2.5) << "at x = " << x;
    }
}

// Beside each ala's lateral end the alar groove is deep enough to show from the front: on rows
// through the ala's middle the groove lies at least 1 mm below the cheek just beyond it (0.6,
// as it was: the wing ran out into the cheek with hardly a line).
TEST_F(NoseAndBrow, TheAlarGrooveShowsBesideTheWing) {
    for (double y : {-44.0, -45.0, -46.0})
        for (double s : {1.0, -1.0}) {
            const Sample crest = frontmost_on_row(y, s * 12, s * 15);
            const Sample crease = first_hollow_on_row(y, crest.at, s * 24);
            const Sample cheek = frontmost_on_row(y, crease.at, crease.at + s * 4);
            EXPECT_GT(cheek.z - crease.z, 1.0) << "at (" << crease.at << ", " << y << ")";
        }
}

}  // namespace
}  // namespace yuz::test
