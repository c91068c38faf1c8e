#pragma once
// The inner mouth as rings behind the lip line: the lips' inner surfaces turn in from the line
// between the lips, open into the vestibule in front of the teeth, then into the oral cavity
// (cheeks, palate, floor) and close at the throat. Sized to hold the dental arch and the
// tongue of HEAD-NOTES with room to spare.

#include "head_shape.h"
#include "mouth_chart.h"

namespace yuz::headgen {

class MouthInterior {
  public:
    MouthInterior(const HeadShape& shape, const MouthChart& chart);

    // The point at angle `alpha` around the mouth (as on the lip line), `depth` mm behind it.
    dvec3 point(double alpha, double depth) const;
    double depth_of_ring(int k, int rings) const;  // k = 1 next to the lip line
    double max_depth() const { return 78.0; }
    dvec3 throat_point() const;

  private:
    const HeadShape& shape_;
    const MouthChart& chart_;
    Curve half_width_, upper_, lower_, corner_recess_;
};

}  // namespace yuz::headgen
