// The eyes: three spheres whose iris and pupil show as discs of the given diameters, turned by
// the gaze about x and y within the limits, the pupil always on the eyeball; and each iris
// turned temporally from the line of sight by the eye's angle kappa.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "face/eye_spheres.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

// Radius of the circle where two spheres meet.
float meeting_radius(const Sphere& a, const Sphere& b) {
    const float d = glm::length(b.center - a.center);
    const float x = (d * d + a.radius * a.radius - b.radius * b.radius) / (2 * d);
    return std::sqrt(a.radius * a.radius - x * x);
}

const PosedSphere& sphere(const PosedHead& h, const std::string& part) {
    for (const auto& s : h.spheres)
        if (s.part == part) return s;
    throw std::runtime_error("no sphere " + part);
}

TEST(Eyes, DiscsHaveTheGivenDiameters) {
    const EyeSpheres e = eye_spheres({0, 0, 0}, 12, 11.8f, 3.5f, {0, 0, 1});
    EXPECT_NEAR(2 * meeting_radius(e.eyeball, e.iris), 11.8f, 1e-3);
    EXPECT_NEAR(2 * meeting_radius(e.iris, e.pupil), 3.5f, 1e-3);
    // Each cap stands out of the sphere behind it along the line of sight.
    EXPECT_GT(e.iris.center.z + e.iris.radius, 12.0f);
    EXPECT_GT(e.pupil.center.z + e.pupil.radius, e.iris.center.z + e.iris.radius);
    EXPECT_LT(e.iris.radius, 12.0f);
}

TEST(Eyes, GazeTurnsThePupilOverTheEyeball) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("eyes")));
    const PosedHead rest = pose(head, {});
    const float rest_reach = glm::length(sphere(rest, "eye_left_pupil").center - test::kEyeLeft);
    for (const auto& [yaw, pitch] : std::vector<std::pair<double, double>>{
             {0, 0}, {20, 0}, {-30, 10}, {0, -20}, {15, 15}, {90, 90}}) {
        FaceState state;
        state.gaze_yaw_degrees = yaw;
        state.gaze_pitch_degrees = pitch;
        const PosedHead posed = pose(head, state);
        const PosedSphere& ball = sphere(posed, "eye_left_eyeball");
        const PosedSphere& pupil = sphere(posed, "eye_left_pupil");
        const PosedSphere& iris = sphere(posed, "eye_left_iris");
        EXPECT_EQ(ball.center, test::kEyeLeft);  // the eyeball turns in place
        // The pupil's and iris's centres stay at their distance from the eye's centre...
        EXPECT_NEAR(glm::length(pupil.center - ball.center), rest_reach, 1e-4);
        // ... their discs still meet the eyeball / iris in circles of the same size ...
        EXPECT_NEAR(2 * meeting_radius({ball.center, ball.radius}, {iris.center, iris.radius}),
                    11.8f, 1e-3);
        // ... and the line of sight turns by the (clamped) gaze, with no roll.
        const glm::vec3 dir = glm::normalize(pupil.center - ball.center);
        const double want_yaw = std::clamp(yaw, -35.0, 35.0);
        const double want_pitch = std::clamp(pitch, -25.0, 20.0);
        EXPECT_NEAR(glm::degrees(std::asin(dir.y)), want_pitch, 1e-2);
        EXPECT_NEAR(glm::degrees(std::atan2(dir.x, dir.z)), want_yaw, 1e-2);
    }
}

TEST(Eyes, PupilAndIrisSizesFollowTheState) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("eyes_size")));
    FaceState state;
    state.pupil_diameter_mm = 6.0;
    state.iris_diameter_mm = 12.5;
    const PosedHead posed = pose(head, state);
    const PosedSphere& ball = sphere(posed, "eye_right_eyeball");
    const PosedSphere& iris = sphere(posed, "eye_right_iris");
    const PosedSphere& pupil = sphere(posed, "eye_right_pupil");
    EXPECT_NEAR(2 * meeting_radius({ball.center, ball.radius}, {iris.center, iris.radius}), 12.5f,
                1e-3);
    EXPECT_NEAR(2 * meeting_radius({iris.center, iris.radius}, {pupil.center, pupil.radius}), 6.0f,
                1e-3);
}

// The synthetic head with `kappa_degrees = kappa` on both eyes.
std::filesystem::path head_with_kappa(const std::string& name, const std::string& kappa) {
    const auto dir = test::write_synthetic_head(test::fresh_dir(name));
    std::ifstream in(dir / "head.toml");
    std::string toml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string key = "pupil_diameter = 3.5\n";
    for (auto at = toml.find(key); at != std::string::npos; at = toml.find(key, at + 1))
        toml.insert(at + key.size(), "kappa_degrees = " + kappa + "\n");
    test::write_file(dir / "head.toml", toml);
    return dir;
}

// Angle kappa turns each iris away from the nose (the left eye's towards +x, the right's
// towards -x) on top of the gaze, so that looking ahead an eye shows a little more white
// towards the nose; the eyeball stays where it is.
TEST(Eyes, AngleKappaTurnsEachIrisTemporallyFromTheLineOfSight) {
    const Head head = load_head(head_with_kappa("eyes_kappa", "5.0"));
    for (const double yaw : {0.0, 20.0}) {
        FaceState state;
        state.gaze_yaw_degrees = yaw;
        const PosedHead posed = pose(head, state);
        for (const auto& [side, kappa] : {std::pair{"left", 5.0}, std::pair{"right", -5.0}}) {
            const std::string eye = std::string("eye_") + side + "_";
            const PosedSphere& ball = sphere(posed, eye + "eyeball");
            const glm::vec3 dir = glm::normalize(sphere(posed, eye + "iris").center - ball.center);
            EXPECT_NEAR(glm::degrees(std::atan2(dir.x, dir.z)), yaw + kappa, 1e-2) << side;
            EXPECT_NEAR(dir.y, 0.0f, 1e-5) << side;
        }
    }
}

TEST(Eyes, AKappaPastTenDegreesIsAnErrorNamingItsLine) {
    const std::string message = test::head_load_error(head_with_kappa("eyes_kappa_bad", "12"));
    EXPECT_NE(message.find("head.toml:"), std::string::npos) << message;
    EXPECT_NE(message.find("kappa_degrees"), std::string::npos) << message;
    EXPECT_NE(message.find("must be from -10 to 10"), std::string::npos) << message;
}

}  // namespace
}  // namespace yuz
