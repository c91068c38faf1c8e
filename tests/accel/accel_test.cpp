#include <gtest/gtest.h>

#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "accel/accel_scene.h"

namespace yuz::accel {
namespace {

// A unit square at z = 0 facing +z, two triangles.
struct Square {
    std::vector<glm::vec3> positions{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    std::vector<glm::uvec3> triangles{{0, 1, 2}, {0, 2, 3}};
};

Ray down_z(float x, float y, float time = 0) {
    Ray r;
    r.origin = {x, y, 5};
    r.direction = {0, 0, -1};
    r.time = time;
    return r;
}

GeometryInput one_mesh(const std::vector<glm::vec3>& p, const Square& s) {
    GeometryInput in;
    TriangleMeshInput m;
    m.positions = {p};
    m.triangles = s.triangles;
    in.meshes.push_back(m);
    return in;
}

TEST(AccelScene, HitsTrianglesAndSpheresWithTheirOwnIndices) {
    Square sq;
    GeometryInput in = one_mesh(sq.positions, sq);
    std::vector<glm::vec4> eyes{{3, 0, 0, 0.5f}, {-3, 0, 0, 0.25f}};
    in.sphere_sets.push_back({{eyes}});
    AccelScene accel;
    accel.update(in);
    Hit h = accel.intersect(down_z(0.5f, 0.2f));
    ASSERT_EQ(h.kind, HitKind::Mesh);
    EXPECT_EQ(h.index, 0u);
    EXPECT_NEAR(h.t, 5.0f, 1e-5f);
    Hit s = accel.intersect(down_z(-3, 0.2f));
    ASSERT_EQ(s.kind, HitKind::Sphere);
    EXPECT_EQ(s.primitive, 1u);
    // An exact sphere: t = 5 - sqrt(r^2 - 0.2^2).
    EXPECT_NEAR(s.t, 5.0f - std::sqrt(0.0625f - 0.04f), 1e-4f);
    EXPECT_FALSE(accel.intersect(down_z(-3, 0.3f)).hit());
    EXPECT_TRUE(accel.occluded(down_z(0, 0)));
    Ray short_ray = down_z(0, 0);
    short_ray.tfar = 4;
    EXPECT_FALSE(accel.occluded(short_ray));
}

TEST(AccelScene, RefitsSmallPoseChangesAndRebuildsLargeOnes) {
    Square sq;
    AccelScene accel;
    BuildStats first = accel.update(one_mesh(sq.positions, sq));
    EXPECT_FALSE(first.refit);
    std::vector<glm::vec3> moved = sq.positions;
    for (glm::vec3& p : moved) p.z += 0.01f;
    BuildStats small = accel.update(one_mesh(moved, sq));
    EXPECT_TRUE(small.refit);
    EXPECT_NEAR(accel.intersect(down_z(0, 0)).t, 4.99f, 1e-5f);
    for (glm::vec3& p : moved) p.x += 2.0f;
    BuildStats large = accel.update(one_mesh(moved, sq));
    EXPECT_FALSE(large.refit);
    EXPECT_GT(large.pose_change, 0.5);
    EXPECT_TRUE(accel.intersect(down_z(2.5f, 0)).hit());
    EXPECT_FALSE(accel.intersect(down_z(-0.5f, 0)).hit());
}

TEST(AccelScene, RigidPartsFollowTheirInstanceTransform) {
    Square sq;
    GeometryInput in;
    TriangleMeshInput m;
    m.positions = {sq.positions};
    m.triangles = sq.triangles;
    m.rigid = true;
    m.transforms = {glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 1))};
    in.meshes.push_back(m);
    AccelScene accel;
    accel.update(in);
    Hit h = accel.intersect(down_z(10.5f, 0));
    ASSERT_EQ(h.kind, HitKind::Mesh);
    EXPECT_NEAR(h.t, 4.0f, 1e-5f);
    EXPECT_FALSE(accel.intersect(down_z(0, 0)).hit());
}

TEST(AccelScene, MotionStepsMoveGeometryAcrossTheShutter) {
    Square sq;
    std::vector<glm::vec3> later = sq.positions;
    for (glm::vec3& p : later) p.x += 4;
    GeometryInput in;
    in.time_steps = 2;
    TriangleMeshInput m;
    m.positions = {sq.positions, later};
    m.triangles = sq.triangles;
    in.meshes.push_back(m);
    AccelScene accel;
    accel.update(in);
    EXPECT_TRUE(accel.intersect(down_z(0, 0, 0.0f)).hit());
    EXPECT_FALSE(accel.intersect(down_z(0, 0, 1.0f)).hit());
    EXPECT_TRUE(accel.intersect(down_z(4, 0, 1.0f)).hit());
    EXPECT_TRUE(accel.intersect(down_z(2, 0, 0.5f)).hit());
}

TEST(AccelScene, RejectsInconsistentInput) {
    Square sq;
    GeometryInput in = one_mesh(sq.positions, sq);
    in.time_steps = 2;
    AccelScene accel;
    EXPECT_THROW(accel.update(in), std::invalid_argument);
}

}  // namespace
}  // namespace yuz::accel
