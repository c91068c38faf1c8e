// How much white the default head's eyes show from the front, looking straight ahead: about
// as much towards the nose as away from it, as a real eye's (angle kappa turns its iris a few
// degrees temporally from the line of sight, towards the side that the eye opening's longer
// lateral half would otherwise leave whiter).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

// Distance along the unit ray to the sphere, if it meets it.
std::optional<double> sphere_hit(const glm::dvec3& origin, const glm::dvec3& dir,
                                 const PosedSphere& s) {
    const glm::dvec3 oc = origin - glm::dvec3(s.center);
    const double b = glm::dot(oc, dir), c = glm::dot(oc, oc) - double(s.radius) * s.radius;
    const double disc = b * b - c;
    if (disc < 0) return std::nullopt;
    return -b - std::sqrt(disc);
}

const PosedSphere& sphere(const PosedHead& posed, const std::string& part) {
    for (const PosedSphere& s : posed.spheres)
        if (s.part == part) return s;
    ADD_FAILURE() << "no " << part;
    return posed.spheres.front();
}

// Along rays from straight in front at `dy` from the left eye's centre, how far the white
// shows medial (towards the nose) and lateral of the iris: where the eyeball is the first
// thing a ray meets, before the skin and the iris.
struct WhiteSides {
    double medial = 0, lateral = 0;
};
WhiteSides white_sides(const PosedHead& posed, double dy) {
    const PartSurface face = part_surface(posed, "face");
    const PosedSphere& eyeball = sphere(posed, "eye_left_eyeball");
    const PosedSphere& iris = sphere(posed, "eye_left_iris");
    const glm::dvec3 eye(eyeball.center);
    const auto near = triangles_near(face.positions, face.triangles, [&](const glm::dvec3& p) {
        return std::abs(p.x - eye.x) < 22 && std::abs(p.y - eye.y - dy) < 8 && p.z > eye.z - 5;
    });
    constexpr double kStep = 0.05;
    double iris_lo = 1e9, iris_hi = -1e9;
    std::vector<std::pair<double, bool>> white;  // x, whether the ray sees white
    for (double x = eye.x - 18; x <= eye.x + 18; x += kStep) {
        const glm::dvec3 o{x, eye.y + dy, 250.0}, d{0, 0, -1};
        const auto skin = nearest_hit_among(face.positions, face.triangles, near, o, d);
        const double t_skin = skin ? skin->t : 1e9;
        const auto t_iris = sphere_hit(o, d, iris), t_ball = sphere_hit(o, d, eyeball);
        // The iris's cap stands out of the eyeball; elsewhere its sphere lies inside it.
        const bool on_iris = t_iris && t_ball && *t_iris <= *t_ball;
        if (on_iris && *t_iris < t_skin) {
            iris_lo = std::min(iris_lo, x);
            iris_hi = std::max(iris_hi, x);
        }
        white.emplace_back(x, t_ball && *t_ball < t_skin && !on_iris);
    }
    WhiteSides w;
    for (const auto& [x, is_white] : white) {
        if (!is_white) continue;
        if (x < iris_lo) w.medial += kStep;
        if (x > iris_hi) w.lateral += kStep;
    }
    return w;
}

// At the pupil's height and 1.5 mm above and below it, the white medial of the iris is within
// a millimetre of the white lateral of it, and each is at least 3.5 mm. With the iris on the
// line of sight it was 3.6 mm medial and 5.9 lateral, and the eyes read a little small and set
// apart.
TEST(EyeWhite, LookingAheadTheEyeShowsAsMuchWhiteEachSideOfTheIris) {
    const PosedHead posed = pose(default_head(), FaceState{});
    for (const double dy : {-1.5, 0.0, 1.5}) {
        const WhiteSides w = white_sides(posed, dy);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%+.1f mm: white %.2f mm medial, %.2f lateral\n", dy, w.medial,
                        w.lateral);
        EXPECT_GT(w.medial, 3.5) << dy;
        EXPECT_GT(w.lateral, 3.5) << dy;
        EXPECT_LT(std::abs(w.medial - w.lateral), 1.0) << dy;
    }
}

}  // namespace
}  // namespace yuz::test
