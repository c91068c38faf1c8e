#include "mouth_chart.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace yuz::headgen {

namespace {
dvec3 lip_crease(const HeadShape& shape, double x) {
    return shape.cast_in({x, shape.stomion_y(std::abs(x)), 200.0}, {0.0, 0.0, -1.0});
}
}  // namespace

MouthChart::MouthChart(const HeadShape& shape) : shape_(shape) {
    star_ = shape.measures().star_center;
    lip_center_ = lip_crease(shape, 0.0);
    dist_ = glm::length(lip_center_ - star_);
    e3_ = glm::normalize(lip_center_ - star_);
    e1_ = {1.0, 0.0, 0.0};
    e2_ = glm::cross(e3_, e1_);
    const double half = shape.measures().mouth_half_width;
    constexpr int kSamples = 500;
    for (int k = 0; k <= kSamples; ++k) {
        const double x = half * k / kSamples;
        const dvec3 d = glm::normalize(lip_crease(shape, x) - star_);
        const double a = glm::dot(d, e1_), b = glm::dot(d, e2_), c = glm::dot(d, e3_);
        xs_.push_back(x);
        chart_x_.push_back(2 * dist_ * a / (1 + c));
        chart_y_.push_back(2 * dist_ * b / (1 + c));
    }
    // The rings' foci sit a little beyond the lip corners: the cells of a conformal grid
    // shrink to nothing at its foci, and there they would fold over the corners' triangles.
    corner_ = chart_x_.back();
    focal_ = 1.04 * corner_;
}

dvec3 MouthChart::to_dir(double X, double Y) const {
    const double qx = X / (2 * dist_), qy = Y / (2 * dist_);
    const double s = qx * qx + qy * qy;
    return glm::normalize((2 * qx * e1_ + 2 * qy * e2_ + (1 - s) * e3_) / (1 + s));
}

double MouthChart::x_of(double X, double* Y) const {
    const double ax = std::min(std::abs(X), corner_);
    const auto it = std::lower_bound(chart_x_.begin(), chart_x_.end(), ax);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - chart_x_.begin(), 1));
    i = std::min(i, chart_x_.size() - 1);
    const double t = (ax - chart_x_[i - 1]) / std::max(chart_x_[i] - chart_x_[i - 1], 1e-12);
    if (Y) *Y = chart_y_[i - 1] + t * (chart_y_[i] - chart_y_[i - 1]);
    return xs_[i - 1] + t * (xs_[i] - xs_[i - 1]);
}

dvec3 MouthChart::direction(double mu, double alpha) const {
    const double X = focal_ * std::cosh(mu) * std::cos(alpha);
    const double Ye = focal_ * std::sinh(mu) * std::sin(alpha);
    // Bend the straight slit onto the lip line as seen from the star centre; the bend fades
    // away from the mouth, and is mild enough to keep rings from crossing.
    double ycorner = 0;
    x_of(corner_, &ycorner);
    double shear = 0;
    if (std::abs(X) <= corner_)
        x_of(X, &shear);
    else
        shear = ycorner * std::exp(-std::pow((std::abs(X) - corner_) / 20.0, 2));
    return to_dir(X, Ye + shear * std::exp(-std::pow(Ye / 30.0, 2)));
}

double MouthChart::lip_line_mu() const {
    return std::asinh(0.5 * shape_.measures().lip_gap / focal_);
}

dvec3 MouthChart::lip_line_point(double alpha) const {
    // Placed by the same rays as the rings outside it, so the two can never cross; the slit's
    // directions were laid along the crease between the lips, so its two halves land on the
    // crease's two sides.
    return shape_.cast(direction(lip_line_mu(), alpha));
}

}  // namespace yuz::headgen
