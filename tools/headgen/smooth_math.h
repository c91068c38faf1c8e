#pragma once
// Small smooth functions the head's shape is written with: blends, bumps and a monotone curve
// through measured points (so a profile never overshoots between its landmarks).

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace yuz::headgen {

using glm::dvec3;

inline double clamp01(double t) {
    return std::clamp(t, 0.0, 1.0);
}
inline double smoothstep(double a, double b, double x) {
    const double t = clamp01((x - a) / (b - a));
    return t * t * (3.0 - 2.0 * t);
}
// Ken Perlin's quintic step: flat in slope and curvature at both ends, so where a blend
// begins or ends draws no crease in the skin's shading.
inline double smootherstep(double a, double b, double x) {
    const double t = clamp01((x - a) / (b - a));
    return t * t * t * (t * (6 * t - 15) + 10);
}
inline double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

// Polynomial smooth minimum: joins two solids with a fillet of about k millimetres.
inline double smin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}
inline double smax(double a, double b, double k) {
    return -smin(-a, -b, k);
}

// Gaussian bump of height 1 at the origin.
inline double bump2(double dx, double dy, double sx, double sy) {
    return std::exp(-0.5 * ((dx * dx) / (sx * sx) + (dy * dy) / (sy * sy)));
}

// Approximate signed distance to an axis-aligned ellipsoid (negative inside).
inline double ellipsoid(const dvec3& p, const dvec3& c, const dvec3& r) {
    const dvec3 q = (p - c) / r;
    const double k0 = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const dvec3 q2 = q / r;
    const double k1 = std::sqrt(q2.x * q2.x + q2.y * q2.y + q2.z * q2.z);
    if (k1 < 1e-12) return -std::min({r.x, r.y, r.z});
    return k0 * (k0 - 1.0) / k1;
}

// A smooth curve through (x, y) points with increasing x: monotone cubic (Fritsch-Carlson),
// flat beyond the ends.
class Curve {
  public:
    Curve(std::initializer_list<std::pair<double, double>> points) : pts_(points) {
        std::sort(pts_.begin(), pts_.end());
        const std::size_t n = pts_.size();
        slopes_.assign(n, 0.0);
        std::vector<double> d(n > 1 ? n - 1 : 0);
        for (std::size_t i = 0; i + 1 < n; ++i)
            d[i] = (pts_[i + 1].second - pts_[i].second) / (pts_[i + 1].first - pts_[i].first);
        for (std::size_t i = 1; i + 1 < n; ++i)
            if (d[i - 1] * d[i] > 0)
                slopes_[i] = 2.0 / (1.0 / d[i - 1] + 1.0 / d[i]);  // harmonic mean
        if (n > 1) {
            slopes_[0] = d[0];
            slopes_[n - 1] = d[n - 2];
        }
    }
    double operator()(double x) const {
        if (x <= pts_.front().first) return pts_.front().second;
        if (x >= pts_.back().first) return pts_.back().second;
        const auto it = std::upper_bound(pts_.begin(), pts_.end(), std::make_pair(x, -1e300));
        const std::size_t i = static_cast<std::size_t>(it - pts_.begin()) - 1;
        const double x0 = pts_[i].first, x1 = pts_[i + 1].first;
        const double h = x1 - x0, t = (x - x0) / h;
        const double t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * pts_[i].second + (t3 - 2 * t2 + t) * h * slopes_[i] +
               (-2 * t3 + 3 * t2) * pts_[i + 1].second + (t3 - t2) * h * slopes_[i + 1];
    }

  private:
    std::vector<std::pair<double, double>> pts_;
    std::vector<double> slopes_;
};

}  // namespace yuz::headgen
