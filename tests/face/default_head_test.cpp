// The shipped default head (data/heads/default, generated from anatomical measurements) loads
// and poses, and its closed lids cover the eyes.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "face/head_loader.h"
#include "face/pose.h"

namespace yuz {
namespace {

const std::filesystem::path kDefault =
    std::filesystem::path(YUZ_SOURCE_DIR) / "data" / "heads" / "default";

TEST(DefaultHead, ClosedLidsStayOutsideTheEyes) {
    if (!std::filesystem::exists(kDefault / "head.toml")) GTEST_SKIP() << "no default head yet";
    const Head head = load_head(kDefault);
    ASSERT_EQ(head.eyes.size(), 2u);
    ASSERT_FALSE(head.lid_vertices.empty());
    for (double pitch : {-25.0, 0.0, 20.0}) {
        FaceState state;
        state.blink_left = state.blink_right = 1;
        state.gaze_pitch_degrees = pitch;
        const PosedHead posed = pose(head, state);
        for (std::uint32_t v : head.lid_vertices) {
            const Eyelid& lid = head.eyelids[static_cast<std::size_t>(head.skin.lid[v])];
            for (const PosedSphere& s : posed.spheres) {
                const bool same_side =
                    s.part.rfind(lid.side == Side::Left ? "eye_left_" : "eye_right_", 0) == 0;
                if (!same_side) continue;
                EXPECT_GT(glm::length(posed.meshes[0].positions[v] - s.center), s.radius)
                    << "lid vertex " << v << " inside " << s.part << " at pitch " << pitch;
            }
        }
    }
}

}  // namespace
}  // namespace yuz
