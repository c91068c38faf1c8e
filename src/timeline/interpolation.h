#pragma once
// The inbetween schedules of 7.6.2. The thesis places the j-th of n inbetweens between keyframes
// at t1 and t1 + dt, whose pose is the fraction f = j / (n + 1) of the way, at the time
//   cosine ("acceleration"):  t1 + dt * (1 - cos(f * pi / 2))
//   sine   ("deceleration"):  t1 + dt * sin(f * pi / 2)
//   linear:                   t1 + dt * f
// A film renders frames at uniform times instead, so yuz inverts the schedule: a frame at the
// fraction u = (t - t1) / dt of the interval shows the pose fraction f(u) with
//   cosine: f = (2 / pi) * acos(1 - u),  sine: f = (2 / pi) * asin(u),  linear: f = u.
// Both describe the same motion: the pose fraction as a function of time.

#include "timeline/animation_desc.h"

namespace yuz {

// The time fraction (tB_j - t1) / dt of the thesis's j-th of n inbetweens (1 <= j <= n).
double thesis_inbetween_time(Interpolation scheme, int j, int n);

// The pose fraction shown at time fraction u in [0, 1] (clamped outside).
double pose_fraction(Interpolation scheme, double u);

const char* interpolation_name(Interpolation scheme);

}  // namespace yuz
