#include "complexion.h"

#include <cmath>
#include <cstdint>

namespace yuz::headgen {
namespace {

// A soft 3D blob of height 1 at `c`, with these spreads (mm, one sigma) along x, y and z.
double blob(const dvec3& p, const dvec3& c, const dvec3& sigma) {
    const dvec3 d = (p - c) / sigma;
    return std::exp(-0.5 * glm::dot(d, d));
}

// A tint `colour` laid on with weight w (0..1): 1 where w is 0.
dvec3 layer(const dvec3& colour, double w) {
    return dvec3(1.0) + (colour - dvec3(1.0)) * clamp01(w);
}

// The front-most skin vertex that `near` accepts (`fallback` if none): a landmark on the
// surface as it was built, wherever the nose or the lips have been moved to.
template <class Near>
dvec3 front_most(const SkinMesh& mesh, const std::vector<bool>& skin, dvec3 fallback, Near near) {
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const dvec3& p = mesh.positions[v];
        if (skin[v] && near(p) && p.z > fallback.z) fallback = p;
    }
    return fallback;
}

// The front-most skin vertex within 1.5 mm of (x, y) seen from in front.
dvec3 front_point(const SkinMesh& mesh, const std::vector<bool>& skin, double x, double y) {
    return front_most(mesh, skin, {x, y, -1e9},
                      [&](const dvec3& p) { return std::hypot(p.x - x, p.y - y) < 1.5; });
}

// The nose's tip: the skin's most forward point near the midline.
dvec3 nose_tip(const SkinMesh& mesh, const std::vector<bool>& skin) {
    return front_most(mesh, skin, {0, -40, -1e9},
                      [](const dvec3& p) { return std::abs(p.x) < 1.0 && p.y > -60 && p.y < -20; });
}

}  // namespace

std::vector<dvec3> skin_complexion(const HeadShape& shape, const SkinMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<bool> skin(n, false);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (mesh.parts[t] == Part::Skin || mesh.parts[t] == Part::Eyebrow ||
            mesh.parts[t] == Part::Ear)
            for (std::uint32_t v : mesh.triangles[t]) skin[v] = true;

    const HeadMeasures& m = shape.measures();
    const dvec3 tip = nose_tip(mesh, skin);
    const dvec3 ala = front_point(mesh, skin, 12.0, tip.y - 2.5);
    const dvec3 cheek = front_point(mesh, skin, 38.0, -34.0);
    const dvec3 chin = front_point(mesh, skin, 0.0, -100.0);
    const dvec3 eye = m.eye_center;
    // The subnasale, where the moustache's upper border starts under the nose.
    const double nose_base_y = tip.y - 8.0;

    // Colours, as multipliers of the skin's albedo. Blood absorbs green and blue: a flush
    // raises red and lowers the others. The beard's stubble under the skin is dark and cool.
    const dvec3 flush{1.05, 0.95, 0.955};
    const dvec3 nose_flush{1.07, 0.93, 0.94};
    const dvec3 ear_flush{1.07, 0.93, 0.94};
    const dvec3 chin_flush{1.04, 0.96, 0.96};
    const dvec3 round_eyes{0.92, 0.90, 0.95};
    const dvec3 beard{0.90, 0.925, 0.94};
    const dvec3 forehead{1.025, 1.02, 0.97};
    const dvec3 neck{1.03, 1.04, 1.045};
    const dvec3 white_roll{1.09, 1.08, 1.075};
    const dvec3 plica{0.97, 0.82, 0.88};

    std::vector<dvec3> out(n, dvec3(1.0));
    for (std::size_t v = 0; v < n; ++v) {
        if (!skin[v]) continue;
        const dvec3 p = mesh.positions[v];
        const dvec3 q{std::abs(p.x), p.y, p.z};  // the left half: the tint is symmetric
        // Angle round the head from straight ahead (degrees): 0 in front, 90 at the ears.
        const double around = std::atan2(q.x, q.z - 10.0) * 180.0 / M_PI;
        const double jaw_y = shape.jaw_line_y(q.z);

        dvec3 tint(1.0);
        tint *= layer(flush, blob(q, cheek, {17, 14, 16}));
        tint *= layer(nose_flush, blob(q, tip, {5.5, 5.5, 6}) + 0.8 * blob(q, ala, {4.5, 4, 5}));
        // The auricle, standing out of the head's side (rim, lobe and its front).
        tint *= layer(ear_flush, blob(q, {73, -22, -14}, {12, 24, 16}));
        tint *= layer(chin_flush, blob(q, chin, {12, 8, 10}));
        // Round the eye: the upper lid up to the brow and a crescent under the lower lid.
        const dvec3 front_of_eye{eye.x, eye.y, eye.z + 12};
        tint *= layer(round_eyes, blob(q, front_of_eye + dvec3{-1, 1, 0}, {12, 8, 9}) +
                                      0.6 * blob(q, front_of_eye + dvec3{-2, -11, -1}, {9, 4, 7}));
        // Between the caruncle and the white the lid margin's strip is the plica's moist fold,
        // rosier than the skin (it was skin-coloured, a grey wedge beside a pink bead).
        tint *= layer(plica, 0.9 * blob(q, eye + dvec3{-12, -1.2, 11}, {2.5, 2.5, 2.5}));

        // The beard: below a border that runs under the nose, dips over the cheeks past the
        // mouth's corners and rises to the sideburn in front of the ear; on down the throat
        // to about the Adam's apple, not round the neck's sides or under the lips' vermilion.
        const double top = nose_base_y + (-62.0 - nose_base_y) * smoothstep(9, 20, around) +
                           52.0 * smoothstep(24, 80, around);
        double w = smoothstep(top + 4, top - 5, q.y);
        w *= 1.0 - smoothstep(82, 98, around);
        w *= 1.0 - smoothstep(-135, -160, q.y);
        tint *= layer(beard, w);

        // The white roll along the vermilion borders is paler than the skin over it and bare
        // of stubble: a thin light line that draws the lips' outline (full along the upper
        // lip, fainter along the lower, fading towards the corners with the roll's ridge).
        {
            const double d = shape.lips_field(q) / 0.8;
            const double above = q.y > shape.stomion_y(q.x) ? 1.0 : 0.6;
            tint *= layer(white_roll, above * std::exp(-0.5 * d * d) * shape.white_roll_fade(q.x));
        }
        tint *= layer(forehead, smoothstep(18, 35, q.y) * (1 - smoothstep(40, 70, around)));
        tint *= layer(neck, smoothstep(jaw_y - 5, jaw_y - 30, q.y));
        out[v] = tint;
    }
    return out;
}

}  // namespace yuz::headgen
