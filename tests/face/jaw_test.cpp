// The jaw: lip corners take a third of the angle, the middle of the lower lip all of it, the
// upper face none; the lower teeth (and the tongue) turn rigidly with it.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

// The angle vertex v turned through about the jaw axis (x) between rest and posed.
double turned_degrees(const Head& head, const glm::vec3& rest, const glm::vec3& now) {
    const glm::vec3 a = rest - head.jaw->pivot, b = now - head.jaw->pivot;
    const double before = std::atan2(a.y, a.z), after = std::atan2(b.y, b.z);
    return -glm::degrees(after - before);  // positive opens (turns the chin down)
}

TEST(Jaw, VerticesTakeTheirShareOfTheAngle) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("jaw")));
    FaceState state;
    state.jaw_degrees = 12;
    const PosedHead posed = pose(head, state);
    int middle = 0, corners = 0;
    for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
        const glm::vec3 rest = head.skin.positions[v], now = posed.meshes[0].positions[v];
        const RegionTag tag = head.skin.tags[v];
        if (tag == RegionTag::Upper || tag == RegionTag::EyeBlink) {
            EXPECT_EQ(rest, now) << v;
            continue;
        }
        // The lip line (BOTH) and the lower face turn by their weight's share.
        EXPECT_NEAR(turned_degrees(head, rest, now), 12 * head.skin.jaw_weights[v], 1e-3) << v;
        EXPECT_NEAR(rest.x, now.x, 1e-4);
        if (tag == RegionTag::Both && std::abs(rest.x) < 1e-3f) {
            EXPECT_NEAR(turned_degrees(head, rest, now), 12, 1e-3);  // middle of the lower lip
            ++middle;
        }
        if (tag == RegionTag::Both && std::abs(std::abs(rest.x) - 28) < 1e-3f) {
            EXPECT_NEAR(turned_degrees(head, rest, now), 4, 1e-3);  // the corners: a third
            ++corners;
        }
    }
    EXPECT_EQ(middle, 1);
    EXPECT_EQ(corners, 2);
}

TEST(Jaw, LowerTeethAndTongueTurnRigidlyWithIt) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("jaw_teeth")));
    FaceState state;
    state.jaw_degrees = 10;
    const PosedHead posed = pose(head, state);
    const PosedHead rest = pose(head, {});
    for (std::size_t m = 0; m < posed.meshes.size(); ++m) {
        const PosedMesh& mesh = posed.meshes[m];
        if (mesh.part == "teeth_upper") {
            EXPECT_EQ(mesh.transform, glm::mat4(1.0f));
        }
        if (mesh.part != "teeth_lower" && mesh.part != "tongue") continue;
        EXPECT_EQ(mesh.positions, rest.meshes[m].positions) << mesh.part;  // only the transform
        const glm::vec3 p = mesh.positions.front();
        const glm::vec3 q = glm::vec3(mesh.transform * glm::vec4(p, 1));
        EXPECT_NEAR(turned_degrees(head, p, q), 10, 1e-3) << mesh.part;
        EXPECT_NEAR(glm::length(q - head.jaw->pivot), glm::length(p - head.jaw->pivot), 1e-3);
    }
    // Beyond the limit, the jaw stops at max_degrees.
    state.jaw_degrees = 80;
    EXPECT_EQ(applied_jaw_degrees(head, state), head.jaw->max_degrees);
}

}  // namespace
}  // namespace yuz
