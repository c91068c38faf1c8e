// Posing: a pure function with the same topology for every pose; normals recomputed;
// refinement level 0 is the exact construction.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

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
