// The teeth: 32 closed teeth, two rows of 16, mirror-symmetric; the lower row smaller and
// behind; detail 0 is the thesis's five-sided prism.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "face/mesh_checks.h"
#include "face/teeth.h"

namespace yuz {
namespace {

TeethRow tooth_of(const TeethRow& row, std::size_t i) {
    const std::uint32_t first = row.tooth_first_vertex[i];
    const std::uint32_t end = i + 1 < row.tooth_first_vertex.size()
                                  ? row.tooth_first_vertex[i + 1]
                                  : static_cast<std::uint32_t>(row.positions.size());
    TeethRow one;
    one.positions.assign(row.positions.begin() + first, row.positions.begin() + end);
    for (const auto& t : row.triangles)
        if (t.x >= first && t.x < end) one.triangles.push_back(t - glm::uvec3(first));
    return one;
}

class Teeth : public ::testing::TestWithParam<int> {};

TEST_P(Teeth, ThirtyTwoClosedTeethInMirroredRows) {
    TeethParams params;
    params.detail = GetParam();
    const TeethMeshes teeth = build_teeth(params);
    ASSERT_EQ(teeth.upper.tooth_first_vertex.size(), 16u);
    ASSERT_EQ(teeth.lower.tooth_first_vertex.size(), 16u);
    for (const TeethRow* row : {&teeth.upper, &teeth.lower}) {
        std::size_t triangles = 0;
        for (std::size_t i = 0; i < 16; ++i) {
            const TeethRow tooth = tooth_of(*row, i);
            triangles += tooth.triangles.size();
            EXPECT_TRUE(test::closed_and_consistent(tooth.triangles)) << i;
            EXPECT_GT(test::signed_volume(tooth.positions, tooth.triangles), 0) << i;
        }
        EXPECT_EQ(triangles, row->triangles.size());  // no triangle spans two teeth
        // Symmetric across the sagittal plane x = 0.
        for (const auto& p : row->positions) {
            bool found = false;
            for (const auto& q : row->positions)
                found = found || glm::length(q - glm::vec3(-p.x, p.y, p.z)) < 1e-4f;
            ASSERT_TRUE(found) << p.x << " " << p.y << " " << p.z;
        }
    }
    // Upper crowns rise from the cutting edge; lower ones hang below it, smaller and behind.
    glm::vec3 upper_min(1e9f), upper_max(-1e9f), lower_min(1e9f), lower_max(-1e9f);
    for (const auto& p : teeth.upper.positions)
        upper_min = glm::min(upper_min, p), upper_max = glm::max(upper_max, p);
    for (const auto& p : teeth.lower.positions)
        lower_min = glm::min(lower_min, p), lower_max = glm::max(lower_max, p);
    EXPECT_NEAR(upper_min.y, 0.0f, 1e-4);
    EXPECT_LT(lower_max.y, 0.0f);
    EXPECT_LT(lower_max.z, upper_max.z);
    EXPECT_LT(lower_max.x - lower_min.x, upper_max.x - upper_min.x);
    // The upper incisors' front is at the incisor point (their inner corners, turned with the
    // arch, stand a little further forward).
    EXPECT_NEAR(upper_max.z, 0.0f, 1.5f);
}

INSTANTIATE_TEST_SUITE_P(Details, Teeth, ::testing::Values(0, 1, 3));

TEST(Tooth, DetailZeroIsAFiveSidedPrism) {
    const TeethRow prism = build_tooth(8.5f, 10.5f, 7.0f, 0, 0);
    EXPECT_EQ(prism.positions.size(), 10u);  // a pentagon front and back
    EXPECT_EQ(prism.triangles.size(), 16u);  // 3 + 3 for the pentagons, 2 per side for 5 sides
    // Finer levels are finer.
    EXPECT_GT(build_tooth(8.5f, 10.5f, 7.0f, 0, 2).triangles.size(),
              build_tooth(8.5f, 10.5f, 7.0f, 0, 1).triangles.size());
}

}  // namespace
}  // namespace yuz
