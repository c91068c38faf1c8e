// The default head's ears are shells that stand off the side of the head, with air behind
// them, as real auricles do (a relief on the head's side reads as a mask's ear in profile and
// from behind), and are about as long as a person's.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "database/database.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

// Inside or outside the skin at points along a line in from the side of the head, by the
// parity of the crossings along +x from each point.
std::string insides_along_x(const AxisRays& rays, double y, double z) {
    std::string pattern;
    for (double x = 110; x > 40; x -= 0.25) {
        const char c = rays.crossings({x, y, z}) % 2 ? 'I' : 'o';
        if (pattern.empty() || pattern.back() != c) pattern += c;
    }
    return pattern;
}

TEST(DefaultHeadEars, StandOffTheHeadWithAGapBehindThem) {
    const ObjSkin skin = read_obj_skin(default_head_dir() / "skin.obj");
    const AxisRays rays(skin.positions, skin.triangles, 0, +1);
    // Lines in from the left, 24 mm behind the ear canal, at three heights over the ear's
    // back half: air, the ear, air again, then the head.
    for (double y : {-32.0, -26.0, -20.0})
        EXPECT_EQ(insides_along_x(rays, y, -24.0), "oIoI") << "at y = " << y;
}

TEST(DefaultHeadEars, AreAsLongAsAPersons) {
    const ObjSkin skin = read_obj_skin(default_head_dir() / "skin.obj");
    // The left ear's triangles (the "ear" material, from where it leaves the head), top to
    // bottom: HEAD-NOTES give 60-65 mm.
    double top = -1e9, bottom = 1e9;
    for (std::size_t t = 0; t < skin.triangles.size(); ++t)
        if (skin.materials[t] == "ear")
            for (auto v : skin.triangles[t])
                if (skin.positions[v].x > 0) {
                    top = std::max(top, skin.positions[v].y);
                    bottom = std::min(bottom, skin.positions[v].y);
                }
    EXPECT_GT(top - bottom, 58.0);
    EXPECT_LT(top - bottom, 67.0);
}

// No letter and no expression moves the ears: the face's muscles and the jaw reach no
// vertex of them (a muscle's zone or the jaw's weights spilling onto an ear would make it
// twitch as the face speaks).
TEST(DefaultHeadEars, StayStillWhileTheFaceSpeaksAndEmotes) {
    const Head& head = default_head();
    const auto ear = head.material_index("ear");
    ASSERT_TRUE(ear.has_value());
    std::vector<std::uint32_t> ids;
    for (std::size_t t = 0; t < head.skin.triangles.size(); ++t)
        if (head.skin.triangle_material[t] == *ear)
            for (int k = 0; k < 3; ++k) ids.push_back(head.skin.triangles[t][k]);
    ASSERT_FALSE(ids.empty());
    const auto largest_move = [&](const FaceState& s) {
        const std::vector<glm::dvec3> face = part_surface(pose(head, s), "face").positions;
        double most = 0;
        for (auto v : ids)
            most = std::max(most, glm::length(face[v] - glm::dvec3(head.skin.positions[v])));
        return most;
    };
    for (int i = 0; i < kVisualClassCount; ++i) {
        const auto c = static_cast<VisualClass>(i);
        FaceState s;
        add_pose(s, default_database().posture(c));
        EXPECT_LT(largest_move(s), 0.05) << "posture " << visual_class_letters(c);
    }
    for (Expression e : all_expressions()) {
        FaceState s;
        add_pose(s, pose_at_level(default_database().expression(e), 10));
        EXPECT_LT(largest_move(s), 0.05) << expression_name(e) << " at level 10";
    }
}

}  // namespace
}  // namespace yuz::test
