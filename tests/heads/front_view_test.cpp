// What a camera in front of the default head sees of its lower face: the neck comes out from
// under the jaw, narrower than the jaw's angles, with the jaw's underside over it (which the
// key light leaves as a shadow line); and the nostrils are small slits under the nose, mostly
// hidden by the alae and the columella, not two round holes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

class FrontView : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        skin_ = new ObjSkin(read_obj_skin(default_head_dir() / "skin.obj"));
    }
    static void TearDownTestSuite() { delete skin_; }

    // Half the skin's width at height y, seen from the front: the farthest from the midline
    // of the points where the triangles' edges cross that height in front of z_min (down the
    // neck the vertices are 5 mm apart, and those near a height need not be on its outline).
    static double half_width_at(double y, double z_min = -1e9) {
        double w = 0;
        for (const auto& t : skin_->triangles)
            for (int e = 0; e < 3; ++e) {
                const glm::dvec3 &a = skin_->positions[t[e]], &b = skin_->positions[t[(e + 1) % 3]];
                if ((a.y - y) * (b.y - y) > 0 || a.y == b.y) continue;
                const glm::dvec3 p = a + (y - a.y) / (b.y - a.y) * (b - a);
                if (p.z > z_min) w = std::max(w, std::abs(p.x));
            }
        return w;
    }
    // The skin's girth at height y: the length of its outline there.
    static double girth_at(double y) {
        double length = 0;
        for (const auto& t : skin_->triangles) {
            std::vector<glm::dvec3> cut;
            for (int e = 0; e < 3; ++e) {
                const glm::dvec3 &a = skin_->positions[t[e]], &b = skin_->positions[t[(e + 1) % 3]];
                if ((a.y - y) * (b.y - y) < 0) cut.push_back(a + (y - a.y) / (b.y - a.y) * (b - a));
            }
            if (cut.size() == 2) length += glm::length(cut[0] - cut[1]);
        }
        return length;
    }
    static double chin_y() {
        double y = 1e9;
        for (const auto& p : skin_->positions)
            if (std::abs(p.x) < 1.5 && p.z > 50) y = std::min(y, p.y);
        return y;
    }

    // The nearest triangle along the ray among `candidates`.
    static std::optional<TriangleHit> first_hit(const std::vector<std::size_t>& candidates,
                                                const glm::dvec3& origin, const glm::dvec3& dir) {
        return nearest_hit_among(skin_->positions, skin_->triangles, candidates, origin, dir);
    }
    static glm::dvec3 normal_of(std::size_t k) {
        const auto& tr = skin_->triangles[k];
        const glm::dvec3 &a = skin_->positions[tr[0]], &b = skin_->positions[tr[1]],
                         &c = skin_->positions[tr[2]];
        return glm::normalize(glm::cross(b - a, c - a));
    }
    // Triangles with a corner inside the box.
    static std::vector<std::size_t> triangles_in(const glm::dvec3& lo, const glm::dvec3& hi) {
        return triangles_near(skin_->positions, skin_->triangles, [&](const glm::dvec3& p) {
            return glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi));
        });
    }

    static ObjSkin* skin_;
};
ObjSkin* FrontView::skin_ = nullptr;

// The jaw's angles are 100-106 mm apart (HEAD-NOTES' bigonial width is 100-105 mm; it was
// 111), and from the front the neck just under them (down to 20 mm under the chin) is
// narrower than that; lower down it broadens towards the shoulders, as the
// sternocleidomastoids take it out towards the collarbones (it was one 114 mm column from the
// jaw to the collar; then 94 mm at its narrowest, pinched in under the jaw, a pedestal's).
TEST_F(FrontView, TheNeckIsNarrowerThanTheJaw) {
    const double jaw = 2 * half_width_at(-100, -10);
    EXPECT_GT(jaw, 100.0);
    EXPECT_LT(jaw, 106.0);
    double narrowest = 1e9, widest = 0;
    for (double y = chin_y() - 8; y > chin_y() - 20; y -= 2) {
        const double w = 2 * half_width_at(y);
        narrowest = std::min(narrowest, w);
        widest = std::max(widest, w);
    }
    EXPECT_LT(widest, jaw - 1.0) << "the neck under the jaw is as broad as the jaw";
    EXPECT_GT(narrowest, 97.0) << "the neck under the jaw is pinched in";
    const double middle = 2 * half_width_at(-160), base = 2 * half_width_at(-192);
    EXPECT_GT(middle, narrowest + 4.0) << "the neck does not broaden below the jaw";
    EXPECT_GT(base, middle + 8.0) << "the neck does not broaden towards the shoulders";
    EXPECT_LT(base, 140.0);
}

// The neck is not as thin as it was: 130-150 mm under the eyes (under the jaw, round the
// Adam's apple) it is at least 345 mm round (it was 309-313 mm, 93 mm wide and 107 deep, then
// 327-331 and 94 wide, then 338-342 and 117 deep). An adult man's is 370-400 mm and a woman's about 330, so it is still
// slim: its width just under the jaw is held inside the jaw's angles by the test above.
TEST_F(FrontView, TheNeckIsNotThin) {
    for (double y = -130; y >= -150; y -= 10) {
        std::printf("neck at y %.0f: %.1f mm round, %.1f mm wide\n", y, girth_at(y),
                    2 * half_width_at(y));
        EXPECT_GT(girth_at(y), 345.0) << "at y = " << y;
    }
}

// Just outside the neck's outline seen from the front, rays going up under the jaw's angle
// (6-24 mm in front of the ear canals, between the ramus's back edge and where the jaw narrows
// towards the chin) meet the jaw's underside: skin facing at least 24 degrees down, away from
// a key light above, which leaves a shadow line there (the neck was as wide as the jaw, and
// rays beside it met the jaw's side, facing out; with the narrower neck of before, pinched in
// under the jaw, the underside faced 45 degrees or more down).
TEST_F(FrontView, TheJawOverhangsTheNeck) {
    const double x = half_width_at(-125) + 1.5;
    const auto near = triangles_in({x - 6, -125, -20}, {x + 6, -85, 50});
    for (double z = 6; z <= 24; z += 2) {
        const auto hit = first_hit(near, {x, -125, z}, {0, 1, 0});
        ASSERT_TRUE(hit) << "no jaw over (" << x << ", -125, " << z << ")";
        const glm::dvec3 n = normal_of(hit->triangle);
        EXPECT_LT(n.y, -0.4) << "at z = " << z << " the skin over the neck faces ("
                                            << n.x << ", " << n.y << ", " << n.z << ")";
    }
}

// Seen straight from the front, the left nostril's dark skin shows as a slit, at least twice
// as wide as it is tall and under 3.5 mm tall anywhere (a round hole in a sloping underside, it
// showed 5.8 mm wide and 4.5 tall).
TEST_F(FrontView, TheNostrilsAreSlitsFromTheFront) {
    constexpr double kStep = 0.25;  // mm between rays
    const auto near = triangles_in({-0.5, -56, 80}, {17, -38, 130});
    std::map<int, int> rows_per_column;  // nostril hits per column of rays
    for (int i = 0; i * kStep < 17; ++i)
        for (int j = 0; - 56 + j * kStep < -38; ++j) {
            const glm::dvec3 o{i * kStep + 0.013, -56 + j * kStep + 0.017, 200.0};
            const auto hit = first_hit(near, o, {0, 0, -1});
            if (hit && skin_->materials[hit->triangle] == "nostril") ++rows_per_column[i];
        }
    ASSERT_FALSE(rows_per_column.empty()) << "no nostril in sight";
    int tallest = 0;
    for (const auto& [column, rows] : rows_per_column) tallest = std::max(tallest, rows);
    const double height = tallest * kStep, width = rows_per_column.size() * kStep;
    EXPECT_LT(height, 3.5);
    EXPECT_GT(width, 2 * height) << "width " << width << " mm, height " << height << " mm";
}

}  // namespace
}  // namespace yuz::test
