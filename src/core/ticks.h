#pragma once
// Integer time. One tick is one flick (1/705,600,000 s): every common frame rate (24, 25, 30,
// 48, 50, 60, 120) and audio rate (44.1 kHz, 48 kHz) is a whole number of ticks, so frames,
// letters and audio samples never drift apart.

#include <cmath>
#include <cstdint>

namespace yuz {

using Ticks = std::int64_t;
inline constexpr Ticks kTicksPerSecond = 705'600'000;

constexpr Ticks ticks_from_seconds_exact(std::int64_t s) { return s * kTicksPerSecond; }
inline Ticks ticks_from_seconds(double s) { return static_cast<Ticks>(std::llround(s * kTicksPerSecond)); }
inline Ticks ticks_from_ms(double ms) { return ticks_from_seconds(ms / 1000.0); }
constexpr double seconds_from_ticks(Ticks t) { return static_cast<double>(t) / kTicksPerSecond; }

// Ticks per frame at an integer frame rate (exact for the rates above).
constexpr Ticks ticks_per_frame(int fps) { return kTicksPerSecond / fps; }

}  // namespace yuz
