// Posing: a pure function with the same topology for every pose; normals recomputed;
// refinement level 0 is the exact construction.

#include <gtest/gtest.h>

#include <cmath>

#include <fmt/core.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

FaceState busy_state() {
    FaceState s;
    s.muscles["L_Zygomatic_Major"] = 0.8;
    s.muscles["R_Frontalis"] = 0.5;
    s.jaw_degrees = 9;
    s.gaze_yaw_degrees = 10;
    s.blink_right = 0.6;
    TongueShape t = thesis_rest_tongue();
    t.sections[3].height = 0.5;
    s.tongue = t;
    return s;
}

void expect_same_topology(const PosedHead& a, const PosedHead& b) {
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        EXPECT_EQ(a.meshes[m].part, b.meshes[m].part);
        EXPECT_EQ(a.meshes[m].positions.size(), b.meshes[m].positions.size());
        EXPECT_EQ(a.meshes[m].triangles, b.meshes[m].triangles);
        EXPECT_EQ(a.meshes[m].triangle_material, b.meshes[m].triangle_material);
    }
    ASSERT_EQ(a.spheres.size(), b.spheres.size());
}

TEST(Pose, PartsAndTopologyAreTheSameForEveryPose) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("pose")));
    const PosedHead rest = pose(head, {});
    const PosedHead busy = pose(head, busy_state());
    expect_same_topology(rest, busy);
    std::vector<std::string> parts;
    for (const auto& m : rest.meshes) parts.push_back(m.part);
    EXPECT_EQ(parts, (std::vector<std::string>{"face", "teeth_upper", "teeth_lower", "tongue"}));
    std::vector<std::string> spheres;
    for (const auto& s : rest.spheres) spheres.push_back(s.part);
    EXPECT_EQ(spheres,
              (std::vector<std::string>{"eye_left_eyeball", "eye_left_iris", "eye_left_pupil",
                                        "eye_right_eyeball", "eye_right_iris", "eye_right_pupil"}));
    EXPECT_NE(rest.meshes[0].positions, busy.meshes[0].positions);
    // Pure: the same state gives the same geometry, bit for bit.
    EXPECT_EQ(pose(head, busy_state()).meshes[0].positions, busy.meshes[0].positions);
    for (const auto& m : busy.meshes)
        for (std::uint32_t mat : m.triangle_material) EXPECT_LT(mat, busy.materials.size());
}

// A muscle that pulls a lid up and back into the eye slides it up over the eyeball instead:
// every vertex of the lower lid keeps its distance from the eye's centre (the lids of the
// synthetic head rest on a shell 1 mm over the eyeball), and the lid's margin still rises.
TEST(Pose, MusclesSlideTheLidsOverTheEyeballNotIntoIt) {
    using test::kEyeLeft;
    const float e = glm::radians(test::kLowerMarginDegrees);
    const glm::vec3 margin = kEyeLeft + test::kLidShell * glm::vec3(0, std::sin(e), std::cos(e));
    test::SyntheticHead options;
    options.extra_toml = fmt::format(
        "[[muscle]]\nname = \"Lid_Raiser\"\nattachment = [{}, {}, {}]\n"
        "insertion = [{}, {}, {}]\nfall_start = 22\nfall_finish = 40\nzone_degrees = 40\n"
        "clamp = 1.0\ntag = \"UPPER\"\n\n",
        kEyeLeft.x, kEyeLeft.y + 18, kEyeLeft.z - 4, margin.x, margin.y, margin.z);
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("lid_slide"), options));
    FaceState s;
    s.muscles["Lid_Raiser"] = 1.0;
    const PosedHead posed = pose(head, s);
    const auto& rest = head.skin.positions;
    const auto& moved = posed.meshes[0].positions;
    ASSERT_EQ(posed.meshes[0].part, "face");
    int lid = 0;
    float margin_rise = 0;
    for (std::size_t v = 0; v < rest.size(); ++v) {
        const float r = glm::length(rest[v] - kEyeLeft);
        if (std::abs(r - test::kLidShell) > 1e-3f || rest[v].y > kEyeLeft.y) continue;
        ++lid;
        EXPECT_GT(glm::length(moved[v] - kEyeLeft), test::kLidShell - 1e-3f) << v;
        if (glm::length(rest[v] - margin) < 1e-3f) margin_rise = moved[v].y - rest[v].y;
    }
    EXPECT_EQ(lid, test::kLidColumns * test::kLidRows);
    EXPECT_GT(margin_rise, 1.0f);
}

// A muscle that yields to a blink relaxes as that eye closes, and only that eye's blink.
TEST(Pose, AMuscleThatYieldsToABlinkRelaxesAsThatEyeCloses) {
    test::SyntheticHead options;
    options.extra_toml =
        "[[muscle]]\nname = \"Lid_Raiser\"\nattachment = [32, 40, 22]\n"
        "insertion = [32, 17, 23]\nfall_start = 22\nfall_finish = 40\nzone_degrees = 40\n"
        "tag = \"UPPER\"\nyields_to_blink = \"left\"\n\n";
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("yield"), options));
    const auto skin = [&](double blink_left, double blink_right) {
        FaceState s;
        s.muscles["Lid_Raiser"] = 1.0;
        s.blink_left = blink_left, s.blink_right = blink_right;
        return pose(head, s).meshes[0].positions;
    };
    FaceState still;
    still.blink_left = 1.0;
    EXPECT_EQ(skin(1.0, 0.0), pose(head, still).meshes[0].positions);
    EXPECT_NE(skin(0.0, 1.0), skin(0.0, 0.0));  // the right eye's blink moves the right lid ...
    const auto open = skin(0.0, 0.0), right_closed = skin(0.0, 1.0);
    bool raised = false;
    for (std::size_t v = 0; v < open.size(); ++v)
        if (head.skin.positions[v].x > 0) {
            EXPECT_EQ(open[v], right_closed[v]) << v;  // ... but leaves the left raiser be
            raised = raised || open[v] != head.skin.positions[v];
        }
    EXPECT_TRUE(raised);
}

TEST(Pose, NormalsFollowTheDeformation) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("normals")));
    const PosedHead rest = pose(head, {});
    const PosedHead busy = pose(head, busy_state());
    int changed = 0;
    for (std::size_t v = 0; v < rest.meshes[0].normals.size(); ++v) {
        EXPECT_NEAR(glm::length(busy.meshes[0].normals[v]), 1.0f, 1e-4);
        changed += glm::dot(busy.meshes[0].normals[v], rest.meshes[0].normals[v]) < 0.9999f;
    }
    EXPECT_GT(changed, 50);
}

TEST(Pose, RefinementLevelZeroIsExactAndLevelsRefine) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("refine")));
    PoseOptions zero;
    const PosedHead exact = pose(head, busy_state(), zero);
    EXPECT_EQ(exact.meshes[0].positions.size(), head.skin.positions.size());
    PoseOptions one;
    one.refine = 1;
    const PosedHead fine = pose(head, busy_state(), one);
    EXPECT_EQ(fine.meshes[0].triangles.size(), 4 * exact.meshes[0].triangles.size());
    EXPECT_EQ(fine.meshes[3].triangles.size(), 4 * exact.meshes[3].triangles.size());
    // A prepared refinement gives the same result as one built per call.
    const HeadRefinement prepared = make_refinement(head, 1);
    one.refinement = &prepared;
    EXPECT_EQ(pose(head, busy_state(), one).meshes[0].positions, fine.meshes[0].positions);
    expect_same_topology(pose(head, {}, one), fine);
    // The refined surface stays close to the control surface: a flat-ish sheet moves little.
    float far = 0;
    for (std::size_t v = 0; v < exact.meshes[0].positions.size(); ++v)
        far =
            std::max(far, glm::length(fine.meshes[0].positions[v] - exact.meshes[0].positions[v]));
    EXPECT_LT(far, 6.0f);
}

}  // namespace
}  // namespace yuz
