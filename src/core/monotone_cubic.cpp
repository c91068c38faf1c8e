#include "core/monotone_cubic.h"

#include <algorithm>
#include <cassert>

namespace yuz {

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
    fit();
}

MonotoneCubic::MonotoneCubic(std::initializer_list<std::pair<double, double>> points) {
    std::vector<std::pair<double, double>> sorted(points);
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [x, y] : sorted) {
        x_.push_back(x);
        y_.push_back(y);
    }
    fit();
}

void MonotoneCubic::fit() {
    const std::size_t n = x_.size();
    assert(n >= 2 && y_.size() == n);
    std::vector<double> secant(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        assert(x_[k + 1] > x_[k]);
        secant[k] = (y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]);
    }
    slope_.assign(n, 0.0);
    slope_[0] = secant[0];
    slope_[n - 1] = secant[n - 2];
    for (std::size_t k = 1; k + 1 < n; ++k) {
        // Weighted by the lengths of the stretches either side, so unevenly spaced points
        // (landmarks are) still give a curve that does not overshoot.
        const double before = x_[k] - x_[k - 1], after = x_[k + 1] - x_[k];
        const double w1 = 2 * after + before, w2 = after + 2 * before;
        slope_[k] = secant[k - 1] * secant[k] <= 0
                        ? 0.0
                        : (w1 + w2) / (w1 / secant[k - 1] + w2 / secant[k]);
    }
}

double MonotoneCubic::operator()(double x) const {
    const std::size_t n = x_.size();
    if (x <= x_.front()) return y_.front();
    if (x >= x_.back()) return y_.back();
    const std::size_t k = static_cast<std::size_t>(
        std::upper_bound(x_.begin(), x_.end(), x) - x_.begin() - 1);
    const std::size_t i = std::min(k, n - 2);
    const double h = x_[i + 1] - x_[i], s = (x - x_[i]) / h;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * y_[i] + (s3 - 2 * s2 + s) * h * slope_[i] +
           (-2 * s3 + 3 * s2) * y_[i + 1] + (s3 - s2) * h * slope_[i + 1];
}

}  // namespace yuz
