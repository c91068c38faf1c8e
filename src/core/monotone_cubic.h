#pragma once
// A smooth curve through measured points (x increasing): a piecewise cubic with Fritsch and
// Butland's slopes, a weighted harmonic mean of the secants either side that is zero at a peak
// or a dip. It is smooth through every point (no crease where one stretch meets the next),
// never overshoots its neighbours' values, and is flat beyond the ends. Used for the profiles
// the default head is written with and for the tongue's outline between its sections.

#include <initializer_list>
#include <utility>
#include <vector>

namespace yuz {

class MonotoneCubic {
  public:
    // At least two points, x strictly increasing.
    MonotoneCubic(std::vector<double> x, std::vector<double> y);
    // (x, y) pairs in any order.
    MonotoneCubic(std::initializer_list<std::pair<double, double>> points);

    double operator()(double x) const;

  private:
    void fit();
    std::vector<double> x_, y_, slope_;
};

}  // namespace yuz
