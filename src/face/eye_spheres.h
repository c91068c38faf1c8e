#pragma once
// The eye of thesis 4.4: three spheres, eyeball, iris and pupil. The iris and pupil spheres
// are smaller and sit forward along the line of sight, so that each shows as a cap of the
// given diameter standing a little proud of the sphere behind it; gaze turns their centres
// about the eyeball's centre, about x and y only (never z).

#include <glm/vec3.hpp>

namespace yuz {

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 0;
};

struct EyeSpheres {
    Sphere eyeball, iris, pupil;
    glm::vec3 gaze{0, 0, 1};  // unit line of sight
};

// The unit line of sight for yaw (positive towards +x, the face's own left) and pitch
// (positive up) in degrees: +z turned about y by yaw, then about x by pitch.
glm::vec3 gaze_direction(float yaw_degrees, float pitch_degrees);

// The sphere of radius r, centred on the line from `base` along `dir`, whose cap outside the
// sphere (base, R) is a disc of radius `disc` standing `proud` above it on the axis.
Sphere cap_sphere(const Sphere& base, const glm::vec3& dir, float disc, float proud);

// How far the iris stands out of the eyeball, and the pupil out of the iris, on the line of
// sight, as shares of the eyeball's radius: enough for a renderer to tell the surfaces apart
// (0.05 mm on a 12 mm eye), little enough that a lid resting just off the eyeball (as lids do,
// a fraction of a millimetre out) still covers them.
inline constexpr float kIrisProud = 0.004f, kPupilProud = 0.002f;

// The three spheres of one eye, diameters in head units.
EyeSpheres eye_spheres(const glm::vec3& center, float eyeball_radius, float iris_diameter,
                       float pupil_diameter, const glm::vec3& gaze);

}  // namespace yuz
