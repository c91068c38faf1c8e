#include "timeline/interpolation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace yuz {

double thesis_inbetween_time(Interpolation scheme, int j, int n) {
    const double f = static_cast<double>(j) / (n + 1);
    const double theta = f * std::numbers::pi / 2;
    switch (scheme) {
        case Interpolation::Cosine:
            return 1 - std::cos(theta);
        case Interpolation::Sine:
            return std::sin(theta);
        case Interpolation::Linear:
            return f;
    }
    return f;
}

double pose_fraction(Interpolation scheme, double u) {
    u = std::clamp(u, 0.0, 1.0);
    switch (scheme) {
        case Interpolation::Cosine:
            return 2 / std::numbers::pi * std::acos(1 - u);
        case Interpolation::Sine:
            return 2 / std::numbers::pi * std::asin(u);
        case Interpolation::Linear:
            return u;
    }
    return u;
}

const char* interpolation_name(Interpolation scheme) {
    switch (scheme) {
        case Interpolation::Cosine:
            return "cosine";
        case Interpolation::Sine:
            return "sine";
        case Interpolation::Linear:
            return "linear";
    }
    return "cosine";
}

}  // namespace yuz
