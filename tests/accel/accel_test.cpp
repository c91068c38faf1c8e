#include <gtest/gtest.h>

#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <embree3/rtcore.h>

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

TEST(AccelScene, PacketsHitWhatSingleRaysHit) {
    // A square, a rigid instance of it, two spheres and a moving copy: every kind of hit, in
    // packets of every size up to full, with rays of different times and lengths.
    Square sq;
    GeometryInput in;
    in.time_steps = 2;
    std::vector<glm::vec3> later = sq.positions;
    for (glm::vec3& p : later) p.x += 0.5f;
    TriangleMeshInput moving;
    moving.positions = {sq.positions, later};
    moving.triangles = sq.triangles;
    in.meshes.push_back(moving);
    TriangleMeshInput rigid;
    rigid.positions = {sq.positions};
    rigid.triangles = sq.triangles;
    rigid.rigid = true;
    rigid.transforms = {glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 1)),
                        glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 1))};
    in.meshes.push_back(rigid);
    std::vector<glm::vec4> eyes{{-3, 0, 0, 0.5f}, {-3, 2, 0, 0.25f}};
    in.sphere_sets.push_back({{eyes, eyes}});
    AccelScene accel;
    accel.update(in);
    std::vector<Ray> rays;
    for (int i = 0; i < 23; ++i) {
        Ray r = down_z(-4.0f + 0.37f * static_cast<float>(i), 0.09f * static_cast<float>(i % 7),
                       static_cast<float>(i % 5) / 4.0f);
        if (i % 6 == 5) r.tfar = 3;  // too short to reach anything
        rays.push_back(r);
    }
    int hits_seen = 0;
    for (int count = 1; count <= AccelScene::kPacketSize; ++count) {
        for (std::size_t first = 0; first + count <= rays.size(); first += count) {
            Hit packet[AccelScene::kPacketSize];
            accel.intersect_packet(&rays[first], count, packet);
            for (int k = 0; k < count; ++k) {
                Hit one = accel.intersect(rays[first + k]);
                ASSERT_EQ(packet[k].kind, one.kind) << "ray " << first + k;
                hits_seen += one.hit();
                if (!one.hit()) continue;
                EXPECT_EQ(packet[k].index, one.index);
                EXPECT_EQ(packet[k].primitive, one.primitive);
                EXPECT_EQ(packet[k].t, one.t);
                EXPECT_EQ(packet[k].u, one.u);
                EXPECT_EQ(packet[k].v, one.v);
            }
        }
    }
    EXPECT_GT(hits_seen, 40);

    // Shadow-ray packets answer as occluded() does, lane by lane; lanes left out answer false.
    int blocked_seen = 0, inactive_seen = 0;
    for (int count = 1; count <= AccelScene::kPacketSize; ++count) {
        for (std::size_t first = 0; first + count <= rays.size(); first += count) {
            bool active[AccelScene::kPacketSize], blocked[AccelScene::kPacketSize];
            for (int k = 0; k < count; ++k) active[k] = (first + k) % 4 != 3;
            accel.occluded_packet(&rays[first], active, count, blocked);
            for (int k = 0; k < count; ++k) {
                if (!active[k]) {
                    EXPECT_FALSE(blocked[k]) << "inactive ray " << first + k;
                    ++inactive_seen;
                    continue;
                }
                ASSERT_EQ(blocked[k], accel.occluded(rays[first + k])) << "ray " << first + k;
                blocked_seen += blocked[k];
            }
        }
    }
    EXPECT_GT(blocked_seen, 30);
    EXPECT_GT(inactive_seen, 10);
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

// A strand of three segments along x at height z, radius r: one tube from x = -1.5 to 1.5.
struct Strand {
    std::vector<glm::vec4> points;
    std::vector<std::uint32_t> segments{0, 1, 2};
    std::vector<std::uint8_t> flags{RTC_CURVE_FLAG_NEIGHBOR_RIGHT,
                                    RTC_CURVE_FLAG_NEIGHBOR_LEFT | RTC_CURVE_FLAG_NEIGHBOR_RIGHT,
                                    RTC_CURVE_FLAG_NEIGHBOR_LEFT};
    Strand(float z, float r) {
        for (float x : {-1.5f, -0.5f, 0.5f, 1.5f}) points.emplace_back(x, 0, z, r);
    }
    CurveSetInput input() const { return {{points}, segments, flags}; }
};

TEST(AccelScene, HitsHairStrandsAsRoundTubesAfterMeshesAndSpheres) {
    Square sq;
    GeometryInput in = one_mesh(sq.positions, sq);
    std::vector<glm::vec4> eye{{3, 0, 0, 0.5f}};
    in.sphere_sets.push_back({{eye}});
    Strand strand(1.0f, 0.1f);
    in.curve_sets.push_back(strand.input());
    AccelScene accel;
    accel.update(in);
    // Straight down onto the tube's top: it lies over the square and hides it.
    Hit h = accel.intersect(down_z(0.2f, 0));
    ASSERT_EQ(h.kind, HitKind::Curve);
    EXPECT_EQ(h.index, 0u);
    EXPECT_EQ(h.primitive, 1u);  // the middle segment
    EXPECT_NEAR(h.t, 5.0f - 1.1f, 1e-3f);
    EXPECT_GT(glm::normalize(h.ng).z, 0.99f);
    // Off the tube's side: the square below.
    EXPECT_EQ(accel.intersect(down_z(0.2f, 0.15f)).kind, HitKind::Mesh);
    // No cap between segments: a ray along the strand's inside meets nothing at the joints.
    Ray inside;
    inside.origin = {-1.4f, 0, 1};
    inside.direction = {1, 0, 0};
    inside.tfar = 2.8f;
    EXPECT_FALSE(accel.occluded(inside));
    // The hair moves with the skin: lowered by 0.5 it refits and is hit lower.
    Strand lower(0.5f, 0.1f);
    GeometryInput moved = one_mesh(sq.positions, sq);
    moved.sphere_sets.push_back({{eye}});
    moved.curve_sets.push_back(lower.input());
    EXPECT_TRUE(accel.update(moved).refit);
    EXPECT_NEAR(accel.intersect(down_z(0.2f, 0)).t, 5.0f - 0.6f, 1e-3f);
}

TEST(AccelScene, RejectsCurveSegmentsPastTheirPoints) {
    Strand strand(1.0f, 0.1f);
    strand.segments.back() = 3;  // would end past the last point
    GeometryInput in;
    in.curve_sets.push_back(strand.input());
    AccelScene accel;
    EXPECT_THROW(accel.update(in), std::invalid_argument);
}

}  // namespace
}  // namespace yuz::accel
