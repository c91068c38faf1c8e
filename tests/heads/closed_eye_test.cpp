// The default head's eyes closed (BLINK): the lids cover the inner corner as a real closed
// eye's do, the caruncle tucked in behind them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/head_files.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

std::vector<glm::dvec3> face_positions(const PosedHead& posed) {
    for (const auto& m : posed.meshes)
        if (m.part == "face") {
            std::vector<glm::dvec3> out;
            for (const auto& p : m.positions)
                out.push_back(glm::dvec3(m.transform * glm::vec4(p, 1.0f)));
            return out;
        }
    return {};
}

// Seen straight from the front, every point where the caruncle shows in the open eye is
// covered by lid skin once the eyes close: no ray along -z over the caruncle's open extent
// (a 0.25 mm grid) meets the caruncle first. (The lids met only as far as 11 mm from the
// pupil's axis and the caruncle, 14-18 mm in, stayed outside them, a pale mound at each inner
// corner.)
TEST(ClosedEye, TheClosedLidsCoverTheCaruncle) {
    const ObjSkin obj = read_obj_skin(default_head_dir() / "skin.obj");
    const Head head = load_head(default_head_dir());
    FaceState closed;
    closed.blink_left = closed.blink_right = 1;
    const std::vector<glm::dvec3> shut = face_positions(pose(head, closed));
    ASSERT_EQ(shut.size(), obj.positions.size());

    for (int side : {+1, -1}) {
        // The caruncle's extent seen from the front at rest, and the skin near it.
        glm::dvec2 lo{1e9}, hi{-1e9};
        for (std::size_t t = 0; t < obj.triangles.size(); ++t) {
            if (obj.materials[t] != "caruncle") continue;
            for (auto v : obj.triangles[t]) {
                const glm::dvec3 p = obj.positions[v];
                if (side * p.x <= 0) continue;
                lo = glm::min(lo, glm::dvec2(p));
                hi = glm::max(hi, glm::dvec2(p));
            }
        }
        ASSERT_LT(lo.x, hi.x);
        std::vector<std::size_t> near;
        for (std::size_t t = 0; t < obj.triangles.size(); ++t) {
            const glm::dvec3 c = (shut[obj.triangles[t][0]] + shut[obj.triangles[t][1]] +
                                  shut[obj.triangles[t][2]]) /
                                 3.0;
            if (c.x > lo.x - 4 && c.x < hi.x + 4 && c.y > lo.y - 4 && c.y < hi.y + 4 && c.z > 0)
                near.push_back(t);
        }
        int rays = 0, on_caruncle = 0;
        glm::dvec2 example{0.0};
        for (double x = lo.x; x <= hi.x; x += 0.25)
            for (double y = lo.y; y <= hi.y; y += 0.25) {
                const auto hit =
                    nearest_hit_among(shut, obj.triangles, near, {x, y, 300.0}, {0.0, 0.0, -1.0});
                if (!hit) continue;
                ++rays;
                if (obj.materials[hit->triangle] == "caruncle") {
                    if (on_caruncle++ == 0) example = {x, y};
                }
            }
        EXPECT_GT(rays, 100) << "side " << side;
        EXPECT_EQ(on_caruncle, 0) << "side " << side << ": " << on_caruncle << " of " << rays
                                  << " rays meet the caruncle in front of the closed lids, e.g."
                                  << " at x " << example.x << ", y " << example.y;
    }
}

}  // namespace
}  // namespace yuz::test
