#include "face/eye_spheres.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace yuz {

glm::vec3 gaze_direction(float yaw_degrees, float pitch_degrees) {
    const float yaw = glm::radians(yaw_degrees), pitch = glm::radians(pitch_degrees);
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

Sphere cap_sphere(const Sphere& base, const glm::vec3& dir, float disc, float proud) {
    const float a = std::min(disc, base.radius * 0.999f);
    // The disc's circle lies on the base sphere at distance h from its centre; a sphere through
    // that circle whose top is `proud` above the base sphere's top has sagitta s over it.
    const float h = std::sqrt(base.radius * base.radius - a * a);
    const float s = (base.radius - h) + proud;
    const float r = (a * a + s * s) / (2 * s);
    return {base.center + dir * (h - (r - s)), r};
}

EyeSpheres eye_spheres(const glm::vec3& center, float eyeball_radius, float iris_diameter,
                       float pupil_diameter, const glm::vec3& gaze) {
    EyeSpheres eye;
    eye.gaze = glm::normalize(gaze);
    eye.eyeball = {center, eyeball_radius};
    eye.iris = cap_sphere(eye.eyeball, eye.gaze, iris_diameter / 2, kIrisProud * eyeball_radius);
    eye.pupil = cap_sphere(eye.iris, eye.gaze, std::min(pupil_diameter, iris_diameter * 0.95f) / 2,
                           kPupilProud * eyeball_radius);
    return eye;
}

}  // namespace yuz
