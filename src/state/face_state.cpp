#include "state/face_state.h"

namespace yuz {

namespace {
double mix(double a, double b, double t) { return a + (b - a) * t; }

std::optional<double> mix_optional(const std::optional<double>& a, const std::optional<double>& b,
                                   double t) {
    if (a && b) return mix(*a, *b, t);
    return a ? a : b;
}
}  // namespace

FaceState lerp(const FaceState& a, const FaceState& b, double t) {
    FaceState r;
    for (const auto& [name, value] : a.muscles) r.muscles[name] = mix(value, 0.0, t);
    for (const auto& [name, value] : b.muscles) {
        auto it = a.muscles.find(name);
        r.muscles[name] = mix(it == a.muscles.end() ? 0.0 : it->second, value, t);
    }
    r.jaw_degrees = mix(a.jaw_degrees, b.jaw_degrees, t);
    if (a.tongue && b.tongue) {
        TongueShape s;
        for (int k = 0; k < 3; ++k) s.base[k] = mix(a.tongue->base[k], b.tongue->base[k], t);
        for (int i = 0; i < 4; ++i) {
            const auto& p = a.tongue->sections[i];
            const auto& q = b.tongue->sections[i];
            s.sections[i] = {mix(p.width, q.width, t), mix(p.height, q.height, t),
                             mix(p.thickness, q.thickness, t), mix(p.length, q.length, t),
                             mix(p.midline, q.midline, t)};
        }
        r.tongue = s;
    } else {
        r.tongue = a.tongue ? a.tongue : b.tongue;
    }
    r.gaze_yaw_degrees = mix(a.gaze_yaw_degrees, b.gaze_yaw_degrees, t);
    r.gaze_pitch_degrees = mix(a.gaze_pitch_degrees, b.gaze_pitch_degrees, t);
    r.blink_left = mix(a.blink_left, b.blink_left, t);
    r.blink_right = mix(a.blink_right, b.blink_right, t);
    r.pupil_diameter_mm = mix_optional(a.pupil_diameter_mm, b.pupil_diameter_mm, t);
    r.iris_diameter_mm = mix_optional(a.iris_diameter_mm, b.iris_diameter_mm, t);
    return r;
}

}  // namespace yuz
