#include "mouth_interior.h"

#include <cmath>

namespace yuz::headgen {

MouthInterior::MouthInterior(const HeadShape& shape, const MouthChart& chart)
    : shape_(shape),
      chart_(chart),
      // The cavity holds the dental arch with 2-3 mm to spare at the back teeth: beside the
      // upper molars' gums it was 34.5 mm off the midline, 31 at 58 mm deep, and the arch
      // widened for a tongue of HEAD-NOTES' width put them through the cheeks.
      half_width_({{0, 25},
                   {3, 25.5},
                   {7, 28},
                   {12, 32},
                   {20, 35.5},
                   {45, 37.5},
                   {58, 35},
                   {66, 26},
                   {72, 15},
                   {76, 7},
                   {78, 3}}),
      upper_({{0, 0},
              {1, 0.5},
              {2, 1.5},
              {3.5, 4.5},
              {5, 9.5},
              {7, 14},
              {10, 16},
              {16, 17.5},
              {30, 18.5},
              {48, 17.5},
              {60, 14},
              {68, 9},
              {74, 4.5},
              {78, 1.5}}),
      lower_({{0, 0},
              {1, 0.5},
              {2, 1.5},
              {3.5, 4.8},
              {5, 10},
              {7, 15},
              {10, 18},
              {16, 20},
              {30, 20.5},
              {48, 19.5},
              {60, 16},
              {68, 10.5},
              {74, 5.5},
              {78, 2}}),
      corner_recess_({{0, 17}, {10, 15}, {25, 10}, {40, 5.5}, {60, 2}, {78, 0}}) {}

double MouthInterior::depth_of_ring(int k, int rings) const {
    return max_depth() * std::pow(static_cast<double>(k) / rings, 1.6);
}

dvec3 MouthInterior::point(double alpha, double depth) const {
    const dvec3 lip = chart_.lip_line_point(alpha);
    const double u = std::cos(alpha), v = std::sin(alpha);
    const double h = v > 0 ? upper_(depth) : lower_(depth);
    const double w = half_width_(depth);
    const dvec3 centre = chart_.crease_center();
    const dvec3 cavity{w * u, shape_.stomion_y(std::abs(w * u)) + h * v,
                       centre.z - depth - corner_recess_(depth) * u * u};
    const dvec3 near{lip.x, lip.y + h * v, lip.z - depth};
    return near + (cavity - near) * smoothstep(0, 8, depth);
}

dvec3 MouthInterior::throat_point() const {
    const dvec3 centre = chart_.crease_center();
    return {0.0, shape_.stomion_y(0) - 1.0, centre.z - max_depth() - 1.5};
}

}  // namespace yuz::headgen
