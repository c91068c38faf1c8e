#pragma once
// A face state: every control of the rig for one instant, as a plain value. The timeline
// produces one per frame (or per motion-blur time step); the face rig poses a head from it.
// It knows nothing of any particular head: muscles are named, and a rig ignores none silently
// (an unknown name is an error when the rig resolves the state).

#include <array>
#include <map>
#include <optional>
#include <string>

namespace yuz {

// One of the tongue's four sections (thesis 4.6, Table 4.2), in head units.
struct TongueSection {
    double width = 0, height = 0, thickness = 0, length = 0, midline = 0;
    bool operator==(const TongueSection&) const = default;
};

// The thesis's tongue parameters: a base point and four sections from the back (index 0) to
// the tip (index 3).
struct TongueShape {
    std::array<double, 3> base{0, 0, 0};
    std::array<TongueSection, 4> sections{};
    bool operator==(const TongueShape&) const = default;
};

struct FaceState {
    // Contraction per muscle name; a muscle that is absent is relaxed (0). Contributions of
    // letters, expressions and overlays are summed; the rig clamps each to its muscle's clamp.
    std::map<std::string, double> muscles;

    // Jaw opening in degrees; positive opens the mouth (the lower jaw turns down).
    double jaw_degrees = 0;

    // The tongue's shape; empty means the head's rest tongue.
    std::optional<TongueShape> tongue;

    // Gaze in degrees: positive yaw looks to the face's own left, positive pitch looks up.
    double gaze_yaw_degrees = 0;
    double gaze_pitch_degrees = 0;

    // Eyelid closure per eye: 0 open, 1 fully closed. "left" is the face's own left.
    double blink_left = 0;
    double blink_right = 0;

    // Pupil and iris diameters in millimetres; empty means the head's rest sizes.
    std::optional<double> pupil_diameter_mm;
    std::optional<double> iris_diameter_mm;

    bool operator==(const FaceState&) const = default;
};

// a + (b - a) * t for every control (muscles missing on one side count as 0; an empty tongue
// or eye size on one side takes the other side's value).
FaceState lerp(const FaceState& a, const FaceState& b, double t);

}  // namespace yuz
