// The default head as the face rig sees it: it loads, every muscle moves it, its lips are
// closed at rest without passing through each other, teeth and tongue hide behind them, and a
// closed lid covers the whole eye.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

using Tris = std::vector<std::array<std::uint32_t, 3>>;
using Skin = PartSurface;

Skin face_of(const PosedHead& posed) { return part_surface(posed, "face"); }

class DefaultHeadRig : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { head_ = new Head(load_head(default_head_dir())); }
    static void TearDownTestSuite() { delete head_; }
    static Head* head_;
};
Head* DefaultHeadRig::head_ = nullptr;

TEST_F(DefaultHeadRig, LoadsWithEverythingTheHeadNeeds) {
    const ObjSkin obj = read_obj_skin(default_head_dir() / "skin.obj");
    EXPECT_EQ(head_->skin.positions.size(), obj.positions.size());
    EXPECT_EQ(head_->muscles.size(), 44u);
    EXPECT_TRUE(head_->jaw.has_value());
    EXPECT_EQ(head_->eyes.size(), 2u);
    EXPECT_EQ(head_->eyelids.size(), 2u);
    EXPECT_TRUE(head_->teeth.has_value());
    EXPECT_TRUE(head_->tongue.has_value());
    EXPECT_TRUE(head_->stomion.has_value());
}

// The head states where its lips meet: on the midline, at the front of the closed lips, with
// the upper incisors' edge 1-3 mm below it and behind it (HEAD-NOTES: 1-3 mm of them show at
// rest once the lips part).
TEST_F(DefaultHeadRig, TheStomionIsWhereTheLipsMeet) {
    ASSERT_TRUE(head_->stomion.has_value());
    const glm::vec3 st = *head_->stomion;
    EXPECT_NEAR(st.x, 0.0f, 1e-3f);
    const glm::vec3 edge = head_->teeth.value().incisor_point;
    EXPECT_GE(st.y - edge.y, 1.0f);
    EXPECT_LE(st.y - edge.y, 3.0f);
    EXPECT_LT(edge.z, st.z - 2.0f);
    // The frontmost lip skin within 0.5 mm of the midline and of its height is at its depth.
    const ObjSkin obj = read_obj_skin(default_head_dir() / "skin.obj");
    double front = -1e9;
    for (std::size_t i = 0; i < obj.positions.size(); ++i) {
        const glm::dvec3& p = obj.positions[i];
        if (std::abs(p.x) < 0.5 && std::abs(p.y - st.y) < 0.5) front = std::max(front, p.z);
    }
    EXPECT_NEAR(front, st.z, 1.0);
}

TEST_F(DefaultHeadRig, EveryMuscleMovesSomeSkin) {
    const Skin rest = face_of(pose(*head_, FaceState{}));
    for (const auto& m : head_->muscles) {
        FaceState s;
        s.muscles[m.name] = 1.0;
        const Skin moved = face_of(pose(*head_, s));
        double most = 0;
        std::size_t moving = 0;
        for (std::size_t v = 0; v < rest.positions.size(); ++v) {
            const double d = glm::length(moved.positions[v] - rest.positions[v]);
            most = std::max(most, d);
            moving += d > 0.05;
        }
        EXPECT_GT(most, 1.0) << m.name << " barely moves the skin";
        EXPECT_GT(moving, 20u) << m.name;
    }
}

// Across the mouth, the lowest point of the upper lip and the highest of the lower lip.
void expect_lips_closed(const Skin& skin, const std::vector<AttrLine>& attr, double stomion_y) {
    for (double x = -20; x <= 20; x += 1.0) {
        double upper = 1e9, lower = -1e9;
        for (std::size_t v = 0; v < skin.positions.size(); ++v) {
            const glm::dvec3& p = skin.positions[v];
            if (std::abs(p.x - x) > 0.7 || p.z < 75 || std::abs(p.y - stomion_y) > 6) continue;
            if (attr[v].tag == "UPPER") upper = std::min(upper, p.y);
            if (attr[v].tag == "LOWER") lower = std::max(lower, p.y);
        }
        ASSERT_LT(upper, 1e8) << x;
        ASSERT_GT(lower, -1e8) << x;
        EXPECT_LT(upper - lower, 0.5) << "lips apart at x = " << x << " mm";
        EXPECT_GT(upper - lower, -0.05) << "lips pass through each other at x = " << x << " mm";
    }
}

TEST_F(DefaultHeadRig, LipsAreClosedAtRestWithoutPassingThroughEachOther) {
    const auto attr = read_attributes(default_head_dir() / "skin.attr");
    const double stomion = head_->stomion.value().y;
    expect_lips_closed(face_of(pose(*head_, FaceState{})), attr, stomion);
}

// b, m and p close the lips whatever else their posture does (Orbicularis Oris, Mentalis).
TEST_F(DefaultHeadRig, TheBilabialPostureClosesTheLipsWithoutPassingThroughEachOther) {
    Diagnostics diags;
    const auto db = load_database(default_head_dir() / ".." / ".." / "database", diags);
    ASSERT_TRUE(db.has_value());
    FaceState b;
    add_pose(b, db->posture(VisualClass::BMP));
    ASSERT_FALSE(b.muscles.empty());
    const auto attr = read_attributes(default_head_dir() / "skin.attr");
    const double stomion = head_->stomion.value().y;
    expect_lips_closed(face_of(pose(*head_, b)), attr, stomion);
}

TEST_F(DefaultHeadRig, OpeningTheJawPartsTheLips) {
    FaceState open;
    open.jaw_degrees = 12;
    const Skin skin = face_of(pose(*head_, open));
    const auto attr = read_attributes(default_head_dir() / "skin.attr");
    double upper = 1e9, lower = -1e9;
    for (std::size_t v = 0; v < skin.positions.size(); ++v) {
        const glm::dvec3& p = skin.positions[v];
        if (std::abs(p.x) > 1 || p.z < 70) continue;
        if (attr[v].tag == "UPPER" && p.y > -80 && p.y < -60) upper = std::min(upper, p.y);
        if (attr[v].tag == "LOWER" && p.y > -100 && p.y < -60) lower = std::max(lower, p.y);
    }
    EXPECT_GT(upper - lower, 10.0);
}

// With the lips closed the mouth is a sealed cavity: a tooth or tongue vertex inside it (or in
// the tissue around it) meets the skin looking sideways, up, down and back, and lies behind the
// line where the lips meet. (Straight ahead it may look through the 0.3 mm rest gap between
// the lips, which is a dark line, not a view into the mouth.)
TEST_F(DefaultHeadRig, TeethAndTongueHideBehindTheClosedLips) {
    const PosedHead posed = pose(*head_, FaceState{});
    const Skin skin = face_of(posed);
    const auto attr = read_attributes(default_head_dir() / "skin.attr");
    const double stomion = head_->stomion.value().y;
    // Where the lips meet, across the mouth: the lowest point of the upper lip in each column.
    std::vector<double> contact_z;
    for (int x = -25; x <= 25; ++x) {
        double best_y = 1e9, z = 0;
        for (std::size_t v = 0; v < skin.positions.size(); ++v) {
            const glm::dvec3& p = skin.positions[v];
            if (std::abs(p.x - x) > 0.7 || p.z < 65 || std::abs(p.y - stomion) > 6) continue;
            if (attr[v].tag != "LOWER" && p.y < best_y) best_y = p.y, z = p.z;
        }
        ASSERT_LT(best_y, 1e8) << x;
        contact_z.push_back(z);
    }
    const auto contact_at = [&](double x) {
        const int i = std::clamp(static_cast<int>(std::lround(x)), -25, 25) + 25;
        return contact_z[static_cast<std::size_t>(i)];
    };
    std::vector<std::pair<AxisRays, const char*>> rays;
    rays.emplace_back(AxisRays(skin.positions, skin.triangles, 0, -1), "-x");
    rays.emplace_back(AxisRays(skin.positions, skin.triangles, 0, +1), "+x");
    rays.emplace_back(AxisRays(skin.positions, skin.triangles, 1, -1), "-y");
    rays.emplace_back(AxisRays(skin.positions, skin.triangles, 1, +1), "+y");
    rays.emplace_back(AxisRays(skin.positions, skin.triangles, 2, -1), "-z");
    std::size_t checked = 0;
    for (const auto& m : posed.meshes) {
        if (m.part == "face") continue;
        std::size_t seen = 0;
        std::string where;
        for (const auto& p : m.positions) {
            const glm::dvec3 q(m.transform * glm::vec4(p, 1.0f));
            const char* escapes =
                q.z > contact_at(q.x) - 1.0 ? "in front of the lips' contact" : nullptr;
            for (const auto& [r, name] : rays) {
                if (r.crossings(q) != 0) continue;
                // Sideways the lips' rest gap is a slit from the cavity out past the corners:
                // a point at its height looks out along a sheet thinner than the gap, which no
                // view of the face shows. A point truly in view sees out 0.3 mm above or below.
                const glm::dvec3 up(0.0, 0.3, 0.0);
                if (name[1] == 'x' && r.crossings(q + up) != 0 && r.crossings(q - up) != 0)
                    continue;
                escapes = name;
            }
            if (escapes) {
                if (seen < 4)
                    where += " (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " +
                             std::to_string(q.z) + ") " + escapes;
                ++seen;
            }
            ++checked;
        }
        EXPECT_EQ(seen, 0u) << m.part << ": vertices seen from outside the closed mouth, e.g."
                            << where;
    }
    EXPECT_GT(checked, 100u);
}

// Rays from an eye's centre through its front: each must leave through the skin beyond the
// eye's surface (eyeball, iris, pupil and the cornea's bulge).
std::vector<glm::dvec3> uncovered_rays(const Head& head, const PosedHead& posed, std::size_t eye) {
    const Skin skin = face_of(posed);
    const Eye& e = head.eyes[eye];
    const glm::dvec3 c(e.center);
    // Near the inner corner a ray runs under the skin of the nose's side and leaves it some
    // 31-35 mm from the centre: covered, so the neighbourhood must reach that far.
    Tris near;
    for (const auto& t : skin.triangles)
        if (glm::length(skin.positions[t[0]] - c) < 45) near.push_back(t);
    const double r = e.eyeball_radius, rc = e.cornea_radius;
    const double cc = r + 2.5 - rc;
    std::vector<glm::dvec3> bad;
    for (int i = -8; i <= 8; ++i)
        for (int j = -8; j <= 8; ++j) {
            const glm::dvec3 d = glm::normalize(glm::dvec3{i * 0.09, j * 0.07, 1.0});
            double surface = r;
            if (rc > 0)
                surface =
                    std::max(surface, cc * d.z + std::sqrt(rc * rc - cc * cc * (1 - d.z * d.z)));
            for (const auto& s : posed.spheres) {
                const glm::dvec3 o =
                    glm::dvec3(s.center) - c;  // farthest point of the sphere on the ray
                const double b = glm::dot(o, d),
                             disc = b * b - (glm::dot(o, o) - s.radius * s.radius);
                if (disc >= 0 && glm::length(glm::dvec3(s.center) - c) < 2 * r)
                    surface = std::max(surface, b + std::sqrt(disc));
            }
            // Covered when the ray's first crossing leaves the head through the skin; one
            // that first meets skin from outside went out through the opening.
            bool leaving = false;
            const auto hit = nearest_hit(skin.positions, near, c, d, &leaving);
            if (!hit || !leaving || *hit < surface + 0.05) {
                bad.push_back(d);
                if (std::getenv("YUZ_TEST_VERBOSE"))
                    std::printf("ray (%g %g %g): hit %g, eye surface %g\n", d.x, d.y, d.z,
                                hit ? *hit : -1.0, surface);
            }
        }
    return bad;
}

TEST_F(DefaultHeadRig, AClosedLidCoversTheWholeEye) {
    FaceState closed;
    closed.blink_left = closed.blink_right = 1;
    const PosedHead shut = pose(*head_, closed);
    const PosedHead open = pose(*head_, FaceState{});
    for (std::size_t e = 0; e < head_->eyes.size(); ++e) {
        const auto bad = uncovered_rays(*head_, shut, e);
        std::string dirs;
        for (std::size_t k = 0; k < std::min<std::size_t>(bad.size(), 4); ++k)
            dirs += " (" + std::to_string(bad[k].x) + ", " + std::to_string(bad[k].y) + ", " +
                    std::to_string(bad[k].z) + ")";
        EXPECT_TRUE(bad.empty()) << "eye " << e << ": " << bad.size()
                                 << " rays from its centre leave"
                                 << " through the closed lid, e.g." << dirs;
        EXPECT_GT(uncovered_rays(*head_, open, e).size(), 50u)
            << "eye " << e << " should be open at rest";
    }
}

}  // namespace
}  // namespace yuz::test
