#pragma once
// Rings around an eye opening, in elliptic coordinates whose foci are the eye's corners (so the
// opening is almond-shaped and the rings never cross), zipped into the mouth-centred rings.
// Ring 0 is the inner edge of the lid margin, set just off the eyeball and cornea; ring
// kMarginSteps + 1 its outer edge on the lid's skin, the rings between round the margin off.
// The upper lid's blink weights are fitted so its margin lands on the lower lid's margin.

#include <algorithm>
#include <cmath>
#include <functional>

#include "head_shape.h"
#include "skin_mesh.h"

namespace yuz::headgen {

class EyePatch {
  public:
    EyePatch(const HeadShape& shape, int around);

    // Whether a point of the left half lies where the left eye's patch goes.
    bool covers(const dvec3& p) const;

    // Adds both patches (left built, right mirrored) and zips them into the holes left in
    // `mesh`; returns the lid's closed_degrees.
    double build_and_zip(SkinMesh& mesh, const std::function<Part(const dvec3&)>& part_of) const;

  private:
    struct Local {
        double mu, t;
    };
    Local local_of(const dvec3& p) const;
    dvec3 ring_direction(double mu, double t) const;
    // The skew terms lean the lids' curves against the canthi's tilt (the outer canthus 2.9
    // mm higher than the inner tilts the plain ellipse, whose upper peak then lay 3 mm lateral
    // of the pupil). kSkew leans both lids; kUpperSkew, weighted by sin^2 t so it fades out
    // before the corners (kSkew alone leaned further folded the upper margin past 45 degrees),
    // raises the upper lid's medial half and lowers its lateral half, so its highest point
    // lies a little medial of the pupil as a real one's (it was 2.2 mm lateral).
    double fissure_mu(double t) const {
        const double s = std::sin(t);
        const double skew = kSkew + (s > 0 ? kUpperSkew * s * s : 0.0);
        return mu0_ + delta_ * s - skew * delta_ * std::sin(2 * t);
    }
    // The ring `off` out from the opening's edge. Near the lateral end the opening's edge
    // closes in on the lateral focus, mu growing in proportion to t from 0 at t = 0 up to
    // about the lid's own by |t| = kLateralTaper (radians), so the lids meet there in a point
    // as at a real lateral canthus (on the eyeball, 6 degrees in from the corner, their edges
    // lie 84 degrees apart; the end of an ellipse, as it was, 112, a rounded corner). The
    // medial end, where the caruncle sits, keeps the ellipse, and so do the rings farther out
    // (kTaperFade), which the head's own rings are zipped to (pinched too, they crossed them).
    double ring_mu(double t, double off) const {
        const double mu = fissure_mu(t);
        if (std::cos(t) <= 0) return mu + off;
        const double a = std::abs(t) / kLateralTaper;
        const double pointed = mu * a / std::pow(1 + std::pow(a, 10), 0.1);  // a, then 1
        const double w = 1 - std::clamp(off / kTaperFade, 0.0, 1.0);
        return mu + off - w * w * (mu - pointed);
    }
    static constexpr double kLateralTaper = 1.4, kTaperFade = 0.4;
    static constexpr double kSkew = -0.3, kUpperSkew = -1.8;
    double eye_surface_radius(double cos_gamma) const;  // eyeball or cornea, from the centre

    const HeadShape& shape_;
    int around_;
    dvec3 eye_, star_, e1_, e2_, e3_;
    double dist_ = 1;
    double ox_ = 0, oy_ = 0, ax_ = 1, ay_ = 0, focal_ = 1;
    double mu0_ = 0.3, delta_ = 0;
    std::vector<double> ring_offset_;
    double hole_margin_ = 0.05;
};

}  // namespace yuz::headgen
