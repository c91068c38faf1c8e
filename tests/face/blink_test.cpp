// Blinks: the upper lid turns about the eye's centre onto the lower lid; it slides over the
// eyeball at its own distance, so nothing pokes through.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

// The lid rows of the synthetic head: after the skin grid, per eye, the upper lid's rows (top
// first, margin last) then the lower lid's (margin first).
std::size_t lid_vertex(int eye, bool upper, int row, int column) {
    const std::size_t skin = 41 * 41;
    const std::size_t per_lid = test::kLidRows * test::kLidColumns;
    return skin + (eye * 2 + (upper ? 0 : 1)) * per_lid + row * test::kLidColumns + column;
}

float largest_gap(const PosedHead& posed, int eye) {
    float gap = 0;
    for (int c = 0; c < test::kLidColumns; ++c) {
        const glm::vec3 upper =
            posed.meshes[0].positions[lid_vertex(eye, true, test::kLidRows - 1, c)];
        const glm::vec3 lower = posed.meshes[0].positions[lid_vertex(eye, false, 0, c)];
        gap = std::max(gap, glm::length(upper - lower));
    }
    return gap;
}

TEST(Blink, ClosesTheLidGapToZero) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("blink")));
    EXPECT_GT(largest_gap(pose(head, {}), 0), 5.0f);
    FaceState state;
    state.blink_left = 1;
    const PosedHead closed = pose(head, state);
    EXPECT_LT(largest_gap(closed, 0), 1e-4f);  // left eye shut
    EXPECT_GT(largest_gap(closed, 1), 5.0f);   // right eye open
    state.blink_left = 0.5;
    const float half = largest_gap(pose(head, state), 0);
    EXPECT_GT(half, 1.0f);
    EXPECT_LT(half, largest_gap(pose(head, {}), 0));
}

TEST(Blink, LidsSlideOverTheEyeballAndNeverPokeThrough) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("blink_shell")));
    for (double blink : {0.0, 0.3, 0.7, 1.0}) {
        FaceState state;
        state.blink_left = state.blink_right = blink;
        state.gaze_pitch_degrees = -25;  // looking down pushes the iris into the closing lid
        const PosedHead posed = pose(head, state);
        float outermost = 0;  // how far the eye's spheres reach from its centre
        for (const auto& s : posed.spheres)
            if (s.part.rfind("eye_left_", 0) == 0)
                outermost = std::max(outermost, glm::length(s.center - test::kEyeLeft) + s.radius);
        for (int row = 0; row < test::kLidRows; ++row)
            for (int c = 0; c < test::kLidColumns; ++c) {
                const glm::vec3 p = posed.meshes[0].positions[lid_vertex(0, true, row, c)];
                EXPECT_NEAR(glm::length(p - test::kEyeLeft), test::kLidShell, 1e-3);
                EXPECT_GT(glm::length(p - test::kEyeLeft), outermost);
            }
    }
}

}  // namespace
}  // namespace yuz
