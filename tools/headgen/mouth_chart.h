#pragma once
// Directions from the head's star centre, laid out in elliptic coordinates about the mouth
// slit: mu = 0 is the line between the lips (its two sides are the two lips), and rings of
// constant mu grow from the lips over the face and the whole head. Composed with a
// stereographic projection about the mouth, the grid is conformal: its cells stay square.

#include <vector>

#include "head_shape.h"

namespace yuz::headgen {

class MouthChart {
  public:
    explicit MouthChart(const HeadShape& shape);

    dvec3 direction(double mu, double alpha) const;  // unit, from the star centre
    dvec3 lip_line_point(double alpha) const;        // sin(alpha) > 0: upper lip copy
    // The lip line is the thin ring at this mu: its two halves, the lips' edges, lie on either
    // side of the crease between the lips, apart by about HeadMeasures::lip_gap.
    double lip_line_mu() const;
    dvec3 axis() const { return e3_; }
    dvec3 crease_center() const { return lip_center_; }

  private:
    dvec3 to_dir(double X, double Y) const;
    double x_of(double X, double* Y) const;  // lip line: chart X -> head x (and chart Y)

    const HeadShape& shape_;
    dvec3 star_, e1_, e2_, e3_, lip_center_;
    double dist_ = 1, focal_ = 1, corner_ = 1;
    std::vector<double> xs_, chart_x_, chart_y_;
};

}  // namespace yuz::headgen
