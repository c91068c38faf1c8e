#pragma once
// The outer skin of the default head as an implicit solid (negative inside), written from
// anatomical landmarks and profile curves: cranium, face (a frontal height field with nose,
// lips, brows, eye sockets, cheeks and chin), jaw, neck to the collar, ears and the lid spheres.
// Every point of it but the inner mouth is reached once by rays from HeadMeasures::star_center,
// which is what makes the skin mesh free of self-intersections by construction.

#include "head_measures.h"
#include "smooth_math.h"

namespace yuz::headgen {

class HeadShape {
  public:
    explicit HeadShape(const HeadMeasures& m);

    double value(const dvec3& p) const;  // < 0 inside the head

    // The first point where the ray from star_center along `dir` (unit) leaves the head.
    dvec3 cast(const dvec3& dir) const;
    // The first point where the ray from `origin` along `dir` enters the head (origin outside).
    dvec3 cast_in(const dvec3& origin, const dvec3& dir) const;

    // Height of the lower border of the jaw at depth z (the face ends below it).
    double jaw_line_y(double z) const;
    // How far (mm, forward) the lips and the chin are brought out over the face's base
    // profile at (|x|, y), and a point of the base head moved by it. The skin is laid out on
    // the base head (value, cast) and then moved, so the mesh away from the mouth is the same
    // whatever the advance; the mouth's muscles and everything placed on the lips move too.
    double mouth_advance(double ax, double y) const;
    dvec3 advanced(const dvec3& p) const;
    // Height of the lip line at |x|: a shallow gull's wing, dipping in the middle, rising a
    // few millimetres out and falling to corners a little lower than the middle.
    double stomion_y(double ax) const;
    // Height of the upper lip's vermilion border over the lip line at |x|: the Cupid's bow.
    double vermilion_top(double ax) const;
    // Depth of the lower lip's vermilion border under the lip line at |x|.
    double vermilion_bottom(double ax) const;
    // How much of the white roll along the borders there is at |x|: all of it in the middle,
    // fading out towards the corners, where the borders meet and the lips fold.
    double white_roll_fade(double ax) const;
    // Regions used for materials (outer skin only), each as a smooth field that is negative
    // inside, so the skin's triangles can be cut along the region's border (region_borders.h).
    double lips_field(const dvec3& p) const;
    double eyebrow_field(const dvec3& p) const;
    double nostril_field(const dvec3& p) const;
    bool in_lips(const dvec3& p) const { return lips_field(p) < 0; }
    bool in_eyebrow(const dvec3& p) const { return eyebrow_field(p) < 0; }
    bool in_nostril(const dvec3& p) const { return nostril_field(p) < 0; }

    const HeadMeasures& measures() const { return m_; }
    // The lids' outer surface: a solid of revolution about the eye's x axis (so a lid turned
    // about that axis in a blink stays on it), thinner towards the eye's corners.
    double lid_radius_at(double dx_from_eye_center) const;

  private:
    double face_front(double ax, double y) const;  // the frontal height field z = H(|x|, y)
    double face_solid(const dvec3& p) const;
    double neck_solid(const dvec3& p) const;

    HeadMeasures m_;
    Curve midline_, half_width_;
    Curve nose_ridge_, nose_half_width_;
    Curve lip_profile_;
};

}  // namespace yuz::headgen
