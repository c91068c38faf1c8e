#include "eye_patch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "hole_zip.h"

namespace yuz::headgen {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// The foci of the opening's elliptic rings, seen from the front (mm from the pupil's axis):
// the fissure 29.9 mm from canthus to canthus (HEAD-NOTES 28-32; with the medial focus at
// 14.5 it was 27.4, small, squinting eyes). The lateral one stays at 14: farther out it left a
// rounded wedge of margin beyond the eyeball. (Only the corner of the wider strip at the
// medial end is the caruncle, kCaruncleReach; the lower margin folds unless the lower lid's
// lowest point stays at 28 degrees below the eye's centre.)
constexpr double kMedialFocus = 17.0, kLateralFocus = 14.0;
// The lid margin's thickness, from its inner edge (against the eye) to its outer one (where the
// lid's skin begins): about 1.6 mm over the middle of each lid, thinning to a hair at the
// corners, where upper and lower margins meet.
constexpr double kMarginThickness = 1.6, kCornerMarginThickness = 0.5;  // mm
// Rings between the margin's inner and outer edges, which round it off like a real lid's
// (with none the margin was one flat strip, folded 140 degrees against the lid's skin).
constexpr int kMarginSteps = 5;
constexpr int kOuterEdge = kMarginSteps + 1;  // ring index of the margin's outer edge
// How far the lower lid's inner edge lies above its outer edge, seen from the eye's centre:
// the margin's rounding (about 1 mm at the lid's middle).
constexpr double kLowerRoll = 4.0 * kDeg, kUpperRoll = 4.0 * kDeg;
// Where the margin is wider than this at the inner corner, it is the caruncle (mm).
constexpr double kCaruncleWidth = 3.8;
// mm, the caruncle's mound over the margin's chord (at 1.2 it stood out as a bead up close)
constexpr double kCaruncleRise = 0.6;
// How far the caruncle reaches from the medial canthus towards the white (mm); beyond, the
// strip is the margin's skin.
constexpr double kCaruncleReach = 3.6;
// How the caruncle's edge towards the white curves back towards the nose above and below the
// canthus's height (mm per mm squared): 0.6 mm back 2.5 mm up or down.
constexpr double kCaruncleEdgeCurve = 0.1;
constexpr double kCaruncleTuck = 34.0 * kDeg;  // the caruncle's turn in a blink, at its inner edge
// How far from the margin the lid's skin blends back onto the head's surface when the
// margin's outer edge stands off it (mm).
constexpr double kMarginBlend = 3.5;
// How far out (in the rings' mu) the lid's skin follows the blink. The brow's muscles leave
// those vertices alone, so where they reach up under the brow a raised brow tears the skin
// along their edge: at 0.42, with the wider fissure's rings, it pulled a pale rectangle of skin
// out of the brow's inner half, and at 0.34 left a seam from the brow down to the inner corner.
constexpr double kLidReach = 0.22;
// Towards the inner corner the closed upper lid's skin this far out (in mu) from the margin
// lands on the lower lid's outer edge, the margin tucked in behind it (the upper margin lies
// deeper there than the lower lid's edge and the caruncle, so landed on the lower margin it
// left the caruncle in front).
constexpr double kCoverOffset = 0.09, kCoverPast = 5.0 * kDeg;
// The upper lid's crease (the supratarsal fold), in the rings' mu out from the margin: at
// 0.19 it lies about 5 mm above the open lid's margin over its middle, just over the lashes'
// tips seen from the front. (Higher, at 0.21-0.25, 6-7 mm up, the profile from the brow down
// to it turned 16-20 degrees in 4 mm, a ledge under the brow.) The skin there sinks
// kCreaseDepth towards the eye's centre, sharply from below (the tarsal plate's top edge) and
// softly from above, where the skin over the orbit folds down over it; it fades out towards
// the canthi (out to sin t = 0.3 its medial end crossed the rings beside the nose's root).
// Rings kCreaseStep (about 0.2 mm) apart carry it: those around it lie 1.3-1.4 mm apart over
// the lid's middle, too coarse for a fold this narrow.
constexpr double kCrease = 0.19, kCreaseBelow = 0.015, kCreaseAbove = 0.04;  // mu
constexpr double kCreaseDepth = 0.8;                                         // mm
constexpr double kCreaseStep = 0.008;                                        // mu
// How far the closed upper lid presses into the lower one where they first meet (mm), as the
// inner edges' overlap did: with any gap left between the two the eye shows through a slit.
constexpr double kPress = 0.05;

dvec3 sphere_dir(double yaw_deg, double pitch_deg) {
    const double f = yaw_deg * kDeg, t = pitch_deg * kDeg;
    return {std::sin(f) * std::cos(t), std::sin(t), std::cos(f) * std::cos(t)};
}

double interpolate(const std::vector<std::pair<double, double>>& xy, double x, bool* inside) {
    if (xy.empty() || x < xy.front().first || x > xy.back().first) {
        if (inside) *inside = false;
        return 0;
    }
    if (inside) *inside = true;
    auto it = std::lower_bound(xy.begin(), xy.end(), std::make_pair(x, -1e300));
    if (it == xy.begin()) return it->second;
    const auto hi = *it, lo = *(it - 1);
    const double t = (x - lo.first) / std::max(hi.first - lo.first, 1e-12);
    return lo.second + t * (hi.second - lo.second);
}

// How far the point p (from the eye's centre) can turn down about the eye's x axis before it
// meets one of the triangles (corners from the eye's centre) or passes under one, in
// radians; infinite if neither happens within a right angle. The point keeps its x and its
// distance rho from the axis, so it runs round a circle in the plane x = p.x: each triangle,
// cut by that plane, is a segment there, and the point may not enter the angles where the
// segment lies at rho or farther out (where it crosses rho, the point meets it; where the
// segment lies farther out all along, as the lower lid does round the inner corner, the point
// would slip in under it).
double room_below(const dvec3& p, const std::vector<std::array<dvec3, 3>>& tris) {
    const double rho = std::hypot(p.y, p.z), theta = std::atan2(p.y, p.z);
    double room = std::numeric_limits<double>::infinity();
    const auto keep = [&](const glm::dvec2& q) {  // q = (y, z) of a point the circle may not pass
        const double down = theta - std::atan2(q.x, q.y);
        if (down >= 0 && down < 0.5 * kPi) room = std::min(room, down);
    };
    for (const auto& tr : tris) {
        glm::dvec2 cut[2];
        int n = 0;
        for (int e = 0; e < 3 && n < 2; ++e) {
            const dvec3 &a = tr[e], &b = tr[(e + 1) % 3];
            const double da = a.x - p.x, db = b.x - p.x;
            if ((da < 0) == (db < 0)) continue;
            const double s = da / (da - db);
            cut[n++] = {a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
        }
        if (n < 2) continue;
        // Along the segment the angle changes monotonically, so the highest angle where it
        // lies at rho or beyond is an end or a crossing of rho (|cut0 + s d| = rho).
        for (const auto& c : cut)
            if (glm::dot(c, c) >= rho * rho) keep(c);
        const glm::dvec2 d = cut[1] - cut[0];
        const double qa = glm::dot(d, d), qb = 2 * glm::dot(cut[0], d),
                     qc = glm::dot(cut[0], cut[0]) - rho * rho;
        const double disc = qb * qb - 4 * qa * qc;
        if (qa <= 0 || disc < 0) continue;
        for (const double sign : {-1.0, 1.0}) {
            const double s = (-qb + sign * std::sqrt(disc)) / (2 * qa);
            if (s >= 0 && s <= 1) keep(cut[0] + s * d);
        }
    }
    return room;
}

}  // namespace

EyePatch::EyePatch(const HeadShape& shape, int around) : shape_(shape), around_(around) {
    const HeadMeasures& m = shape.measures();
    eye_ = m.eye_center;
    star_ = m.star_center;
    e3_ = glm::normalize(eye_ - star_);
    e1_ = glm::normalize(glm::cross(dvec3{0, 1, 0}, e3_));
    e2_ = glm::cross(e3_, e1_);
    dist_ = glm::length(eye_ - star_);

    const auto chart = [&](const dvec3& p, double& u, double& v) {
        const dvec3 d = glm::normalize(p - star_);
        const double c = glm::dot(d, e3_);
        u = dist_ * glm::dot(d, e1_) / c;
        v = dist_ * glm::dot(d, e2_) / c;
    };
    // A point of the lids' outer surface in a direction from the eye's centre.
    const auto on_lid = [&](const dvec3& n) {
        double r = m.lid_radius;
        for (int i = 0; i < 4; ++i) r = shape.lid_radius_at(r * n.x);
        return eye_ + r * n;
    };
    // The foci of the opening's rings, placed on the skin as seen from the front, centred on the
    // pupil's axis, the inner one a little lower than the outer. (Set round the eyeball on the
    // lid sphere, as they were, they came out lateral of the eyeball: seen from the star centre,
    // which lies medial to the eye, the rays graze the eyeball's medial side, so the opening's
    // medial half was foreshortened, its inner end 7 mm from the pupil's axis against 12 mm
    // outside, and an iris turned towards the nose hid under the inner lid.)
    double mx, my, lx, ly;
    const auto on_skin = [&](double x, double y) {
        return shape.cast_in({x, y, 200.0}, {0.0, 0.0, -1.0});
    };
    chart(on_skin(m.eye_center.x - kMedialFocus, m.eye_center.y - 2.2), mx, my);
    chart(on_skin(m.eye_center.x + kLateralFocus, m.eye_center.y + 0.7), lx, ly);
    ox_ = 0.5 * (mx + lx);
    oy_ = 0.5 * (my + ly);
    focal_ = 0.5 * std::hypot(lx - mx, ly - my);
    ax_ = (lx - mx) / (2 * focal_);
    ay_ = (ly - my) / (2 * focal_);

    // Fissure height: highest point of the upper margin (over the top 1-2 mm of the iris) and
    // lowest of the lower (at the bottom of the iris).
    const auto mu_of = [&](const dvec3& p) {
        double u, v;
        chart(p, u, v);
        const double s = (u - ox_) * ax_ + (v - oy_) * ay_, r = -(u - ox_) * ay_ + (v - oy_) * ax_;
        const double a2 = (s * s + r * r) / (focal_ * focal_);
        const double ch2 =
            0.5 * ((a2 + 1) + std::sqrt((a2 + 1) * (a2 + 1) - 4 * s * s / (focal_ * focal_)));
        return std::acosh(std::sqrt(std::max(ch2, 1.0)));
    };
    // (The lids' inner edges lie kUpperRoll below and kLowerRoll above the outer edges these
    // place.)
    const double mu_top = mu_of(on_lid(sphere_dir(-4, 22)));
    const double mu_bottom = mu_of(on_lid(sphere_dir(0, -28)));
    mu0_ = 0.5 * (mu_top + mu_bottom);
    delta_ = 0.5 * (mu_top - mu_bottom);

    // Rings: kOuterEdge + 1 across the margin, then finer near the lids and coarser outwards.
    ring_offset_.assign(kOuterEdge + 1, 0.0);
    double off = 0, step = 0.028;
    // The outermost ring stays within 23 mm of the opening's centre all round, the top of the
    // upper lid included (its mu is mu0 + delta): counted from mu0 alone, a taller opening
    // carried the upper rings over the nose's bridge to the midline, the two eye holes met
    // there, and the hole's boundary, followed on the left half only, came out open.
    const double outer = std::acosh(23.0 / focal_);
    while (mu0_ + std::abs(delta_) + off < outer) {
        off += step;
        step *= 1.12;
        ring_offset_.push_back(off);
    }
    // Finer rings round the upper lid's crease, put in between those (which keep their
    // places, the outermost and the hole it is zipped to with them).
    for (std::size_t k = kOuterEdge + 1; k < ring_offset_.size(); ++k) {
        const double lo = ring_offset_[k - 1], hi = ring_offset_[k];
        if (hi < kCrease - 3 * kCreaseBelow || lo > kCrease + 2 * kCreaseAbove) continue;
        const int parts = static_cast<int>(std::ceil((hi - lo) / kCreaseStep));
        for (int i = 1; i < parts; ++i)
            ring_offset_.insert(ring_offset_.begin() + static_cast<std::ptrdiff_t>(k++),
                                lo + (hi - lo) * i / parts);
    }
    hole_margin_ = 2.2 / (focal_ * std::sinh(mu0_ + ring_offset_.back()));
}

EyePatch::Local EyePatch::local_of(const dvec3& p) const {
    const dvec3 d = glm::normalize(p - star_);
    const double c = glm::dot(d, e3_);
    const double u = dist_ * glm::dot(d, e1_) / c, v = dist_ * glm::dot(d, e2_) / c;
    const double s = (u - ox_) * ax_ + (v - oy_) * ay_, r = -(u - ox_) * ay_ + (v - oy_) * ax_;
    const double a2 = (s * s + r * r) / (focal_ * focal_);
    const double ch2 =
        0.5 * ((a2 + 1) + std::sqrt((a2 + 1) * (a2 + 1) - 4 * s * s / (focal_ * focal_)));
    const double mu = std::acosh(std::sqrt(std::max(ch2, 1.0)));
    const double t = std::atan2(r / std::max(std::sinh(mu), 1e-12), s / std::cosh(mu));
    return {mu, t};
}

dvec3 EyePatch::ring_direction(double mu, double t) const {
    const double s = focal_ * std::cosh(mu) * std::cos(t), r = focal_ * std::sinh(mu) * std::sin(t);
    const double u = ox_ + s * ax_ - r * ay_, v = oy_ + s * ay_ + r * ax_;
    return glm::normalize(e3_ + (u / dist_) * e1_ + (v / dist_) * e2_);
}

bool EyePatch::covers(const dvec3& p) const {
    if (glm::dot(glm::normalize(p - star_), e3_) < 0.8) return false;
    const Local l = local_of(p);
    return l.mu < fissure_mu(l.t) + ring_offset_.back() + hole_margin_;
}

double EyePatch::eye_surface_radius(double cos_gamma) const {
    const HeadMeasures& m = shape_.measures();
    const double rc = m.cornea_radius;
    const double cc = m.eyeball_radius + m.cornea_bulge - rc;  // cornea centre ahead of the eye's
    const double sin2 = std::max(0.0, 1 - cos_gamma * cos_gamma);
    double r = m.eyeball_radius;
    if (cos_gamma > 0) r = std::max(r, cc * cos_gamma + std::sqrt(rc * rc - cc * cc * sin2));
    return r;
}

double EyePatch::build_and_zip(SkinMesh& mesh,
                               const std::function<Part(const dvec3&)>& part_of) const {
    const HeadMeasures& m = shape_.measures();
    const int rings = static_cast<int>(ring_offset_.size());
    const int n = around_;

    const std::vector<std::uint32_t> hole = left_hole_near(mesh, eye_);

    // Ring positions (left eye).
    std::vector<std::vector<dvec3>> pos(static_cast<std::size_t>(rings),
                                        std::vector<dvec3>(static_cast<std::size_t>(n)));
    tbb::parallel_for(0, rings * n, [&](int idx) {
        const int k = idx / n, j = idx % n;
        if (k < kOuterEdge) return;  // the margin's inner rings are placed below
        const double t = 2 * kPi * j / n;
        pos[k][j] = shape_.cast(ring_direction(ring_mu(t, ring_offset_[k]), t));
        // The upper lid's crease.
        const double u = ring_offset_[k] - kCrease, s = std::sin(t);
        if (s <= 0) return;
        const double w = u < 0 ? u / kCreaseBelow : u / kCreaseAbove;
        const double sink = kCreaseDepth * std::exp(-w * w) * smoothstep(0.55, 0.9, s);
        pos[k][j] -= sink * glm::normalize(pos[k][j] - eye_);
    });

    // The inner edge of the margin (ring 0) lies just off the eyeball on a ray from the eye's
    // centre: for the upper lid the ray through the outer edge (ring kOuterEdge), so seen from
    // the eye's centre that margin has no width and a ray from it leaves through the skin or
    // the opening, never in through the margin (which an inner edge set straight behind the
    // outer one did, the lower margin facing the eye). The lower lid's inner edge lies on a
    // ray turned up towards the opening by kLowerRoll, and its margin rounds down from there
    // onto the skin: seen from the eye's centre it faces away, so rays still leave through it.
    std::vector<dvec3> dir(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
        dir[j] = glm::normalize(pos[kOuterEdge][j] - eye_);
        // Turned about the eye's x axis towards the opening: up for the lower lid, down for
        // the upper.
        const double s = std::sin(2 * kPi * j / n);
        const double a = s > 1e-9 ? -kUpperRoll * smoothstep(0.0, 0.5, s)
                                  : kLowerRoll * smoothstep(0.0, 0.5, -s);
        dir[j] = {dir[j].x, dir[j].y * std::cos(a) + dir[j].z * std::sin(a),
                  -dir[j].y * std::sin(a) + dir[j].z * std::cos(a)};
    }

    // Blink: the upper margin turns about the eye's x axis onto the lower margin.
    std::vector<double> turn(static_cast<std::size_t>(n), 0.0);
    double closed = 0;
    {
        const std::vector<dvec3>& d1 = dir;
        std::vector<std::pair<double, double>> lower_beta;  // (x on the unit sphere, elevation)
        for (int j = 0; j < n; ++j)
            if (std::sin(2 * kPi * j / n) <= 1e-9)
                lower_beta.push_back({d1[j].x, std::atan2(d1[j].y, d1[j].z)});
        std::sort(lower_beta.begin(), lower_beta.end());
        // The upper margin lands a little past the lower one, as a real lid presses on it: with
        // any gap left between the two margins the eye shows through a slit along the closed
        // fissure.
        const double overlap = 0.5 * kDeg;
        // Towards the inner corner, where the margin's strip widens into the caruncle, the upper
        // lid's outer edge lands on the lower lid's outer edge at the same x (a turn about the x
        // axis keeps x), so the closed lids meet in front of the caruncle as far as the
        // medial canthus. (Matched by their inner edges alone, which run out before the
        // corner, the upper lid's medial third did not move, and the caruncle stayed outside
        // the closed lids.)
        std::vector<std::pair<double, double>> lower_outer;  // (x, elevation about the x axis)
        for (int j = 0; j < n; ++j)
            if (std::sin(2 * kPi * j / n) <= 1e-9) {
                const dvec3 q = pos[kOuterEdge][j] - eye_;
                lower_outer.push_back({q.x, std::atan2(q.y, q.z)});
            }
        std::sort(lower_outer.begin(), lower_outer.end());
        const auto lower_outer_at = [&](double x) {
            return interpolate(lower_outer,
                               std::clamp(x, lower_outer.front().first, lower_outer.back().first),
                               nullptr);
        };
        int kc = kOuterEdge;
        while (kc + 1 < rings && ring_offset_[kc] < kCoverOffset) ++kc;
        const double reach_c = 1 - smoothstep(0.06, kLidReach, ring_offset_[kc]);
        for (int j = 0; j < n; ++j) {
            const double t = 2 * kPi * j / n;
            if (std::sin(t) <= 1e-9) continue;
            bool inside = false;
            const double lb = interpolate(lower_beta, d1[j].x, &inside);
            const double by_inner = std::atan2(d1[j].y, d1[j].z) - lb + overlap;
            const dvec3 q = pos[kc][j] - eye_;
            const double by_outer = (std::atan2(q.y, q.z) - lower_outer_at(q.x) + kCoverPast) /
                                    reach_c * smoothstep(0.0, 0.2, std::sin(t));
            // From the lids' middle third on (cos t = -0.2), where the inner edges' match
            // runs out towards the corner, the outer edges' takes over.
            const double c = inside ? smoothstep(-0.2, -0.5, std::cos(t)) : 1.0;
            turn[j] = std::max(0.0, lerp(inside ? by_inner : 0.0, by_outer, c));
            closed = std::max(closed, turn[j]);
        }
    }
    // Its radius: just off the eyeball and cornea wherever it passes in a blink (the lower
    // margin matches the upper one that lands on it).
    std::vector<double> r0(static_cast<std::size_t>(n), m.eyeball_radius + 0.2);
    std::vector<std::pair<double, double>> upper_r0;
    for (int j = 0; j < n; ++j) {
        if (std::sin(2 * kPi * j / n) <= 1e-9) continue;
        double r = eye_surface_radius(dir[j].z);
        for (int s = 1; s <= 24; ++s) {
            const double a = turn[j] * s / 24;
            const double z = dir[j].y * std::sin(a) + dir[j].z * std::cos(a);
            r = std::max(r, eye_surface_radius(z));
        }
        r0[j] = r + 0.2;
        upper_r0.push_back({dir[j].x, r0[j]});
    }
    std::sort(upper_r0.begin(), upper_r0.end());
    for (int j = 0; j < n; ++j) {
        if (std::sin(2 * kPi * j / n) > 1e-9) continue;
        bool inside = false;
        const double up = interpolate(upper_r0, dir[j].x, &inside);
        r0[j] = std::max(eye_surface_radius(dir[j].z) + 0.2, inside ? up : 0.0);
    }
    std::vector<double> weight(static_cast<std::size_t>(n), 0.0);
    for (int j = 0; j < n; ++j) weight[j] = closed > 0 ? turn[j] / closed : 0.0;
    for (int j = 0; j < n; ++j) {
        pos[0][j] = eye_ + r0[j] * dir[j];
        // The margin keeps its thickness: where the lid's skin lies closer to the eye than the
        // inner edge plus that (the lower lid takes the upper lid's radius, which clears the
        // cornea), the outer edge stands off it and the lid's skin swells out to meet it,
        // fading back onto the head's surface over kMarginBlend (pushing the outer edge alone
        // folded the lower margin 140 degrees against the skin below it).
        const double t = 2 * kPi * j / n;
        const double thickness = lerp(kCornerMarginThickness, kMarginThickness,
                                      smoothstep(0.0, 0.5, std::abs(std::sin(t))));
        const double lack =
            std::max(0.0, r0[j] + thickness - glm::length(pos[kOuterEdge][j] - eye_));
        if (lack <= 0) continue;
        const dvec3 edge = pos[kOuterEdge][j];
        for (int k = kOuterEdge; k < rings; ++k) {
            const double along = glm::length(pos[k][j] - edge);
            const double push = lack * (1 - smoothstep(0.0, kMarginBlend, along));
            if (push <= 0) break;
            pos[k][j] += push * glm::normalize(pos[k][j] - eye_);
        }
    }
    // The margin's cross-section. The upper one is a flat strip, seen edge-on from the eye's
    // centre (rounded, it would bulge into the opening and, turned onto the lower margin in a
    // blink, sink into it). The lower one leaves its inner edge straight away from the eye and
    // rounds onto the lid's skin without a crease (a cubic Bezier with those end tangents, its
    // control points on the way to where the two tangents meet, as a quarter circle has
    // them); kept off the eye by the inner edge's radius.
    // Where the margin widens into the inner corner's hollow it is the caruncle, a small
    // mound: there the strip bulges out of its chord, forwards, by up to kCaruncleRise (as a
    // plain strip across the hollow it was a concave funnel).
    for (int j = 0; j < n; ++j) {
        const dvec3 p0 = pos[0][j], p3 = pos[kOuterEdge][j];
        const dvec3 corner = p0 + glm::dot(p3 - p0, dir[j]) * dir[j];
        const dvec3 p1 = p0 + 0.55 * (corner - p0), p2 = p3 + 0.55 * (corner - p3);
        const double mound =
            kCaruncleRise *
            smoothstep(kCaruncleWidth - 0.8, kCaruncleWidth + 1.5, glm::length(p3 - p0)) *
            smoothstep(0.0, -0.5, std::cos(2 * kPi * j / n));
        dvec3 out(0.0);
        if (mound > 0) {
            const dvec3 along = pos[kOuterEdge][(j + 1) % n] - pos[kOuterEdge][(j + n - 1) % n];
            out = glm::normalize(glm::cross(p3 - p0, along));
            if (out.z < 0) out = -out;
        }
        for (int k = 1; k < kOuterEdge; ++k) {
            const double s = static_cast<double>(k) / kOuterEdge, u = 1 - s;
            dvec3 p = u * u * u * p0 + 3 * s * u * u * p1 + 3 * s * s * u * p2 + s * s * s * p3;
            p += mound * std::sin(kPi * s) * out;
            const double r = glm::length(p - eye_);
            if (r < r0[j]) p = eye_ + r0[j] * (p - eye_) / r;
            pos[k][j] = p;
        }
    }

    // In a blink the caruncle is pressed back and down into the inner corner, its strip
    // turning with the lid from its outer edge (none) to its inner edge (kCaruncleTuck), so
    // the closed upper lid lies in front of it (left where it was, its mound stood up to 0.7
    // mm in front of the closed lid: a pale mound at each inner corner).
    // The share of the tuck at ring k of the strip: all at its inner edge, none at its outer.
    const auto tuck_share = [&](int k) {
        return k < kOuterEdge ? std::sqrt(1.0 - double(k) / kOuterEdge) : 0.0;
    };
    std::vector<double> tuck(static_cast<std::size_t>(n), 0.0);
    for (int j = 0; j < n; ++j)
        tuck[j] = smoothstep(kCaruncleWidth - 0.8, kCaruncleWidth + 1.5,
                             glm::length(pos[kOuterEdge][j] - pos[0][j])) *
                  smoothstep(0.0, -0.5, std::cos(2 * kPi * j / n));
    // Where the closed upper lid lands. The turns above, the inner edges' match and towards
    // the inner corner the outer edges' (kCoverOffset) with kCoverPast beyond, only set how far
    // the margin sweeps over the eye (its radius r0 clears the cornea all the way): landed by
    // them the upper margin's inner third sank up to 2 mm into the lower lid, and the light
    // scattered under the lower lid's skin showed through it as a thin orange fringe along the
    // closed seam. So each column of the upper lid turns until the first of its points that
    // move with it (the margin's strip and the skin out to kLidReach, each by its share of the
    // turn) meets the lower lid as the blink leaves it (its caruncle tucked), and kPress on.
    // The turn of its column at which each upper lid point meets the lower lid (radians;
    // infinite where it never does).
    std::vector<std::vector<double>> stop_at(
        static_cast<std::size_t>(rings),
        std::vector<double>(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity()));
    {
        const double tuck_turn = std::min(closed, kCaruncleTuck);
        const auto lower_turn = [&](int k, int j) {
            return tuck_turn * tuck[j] * tuck_share(k);
        };
        const auto turned = [&](int k, int j, double a) {
            const dvec3 d = pos[k][j] - eye_;
            return dvec3{d.x, d.y * std::cos(a) - d.z * std::sin(a),
                         d.y * std::sin(a) + d.z * std::cos(a)};
        };
        std::vector<std::array<dvec3, 3>> lower;
        for (int j = 0; j < n; ++j) {
            const int j1 = (j + 1) % n;
            if (std::sin(2 * kPi * j / n) > 1e-9 || std::sin(2 * kPi * j1 / n) > 1e-9) continue;
            for (int k = 0; k + 1 < rings; ++k) {
                const dvec3 a = turned(k, j, lower_turn(k, j)),
                            b = turned(k, j1, lower_turn(k, j1));
                const dvec3 c = turned(k + 1, j, lower_turn(k + 1, j)),
                            d = turned(k + 1, j1, lower_turn(k + 1, j1));
                lower.push_back({a, c, d});
                lower.push_back({a, d, b});
            }
        }
        tbb::parallel_for(0, n, [&](int j) {
            if (std::sin(2 * kPi * j / n) <= 1e-9) return;
            double land = std::numeric_limits<double>::infinity();
            for (int k = 0; k < rings; ++k) {
                const double share = 1 - smoothstep(0.06, kLidReach, ring_offset_[k]);
                if (share <= 0) break;
                const dvec3 p = pos[k][j] - eye_;
                const double room = room_below(p, lower);
                const double rho = std::hypot(p.y, p.z);
                stop_at[k][j] = room / share;
                // (A caruncle's point its own tuck carries past that is no guide.)
                if (room < lower_turn(k, j)) continue;
                land = std::min(land, (room + kPress / rho) / share);
            }
            // Where the strip widens into the caruncle, the lid still closes as far as the
            // first estimate had it (landed where its first point met the lower lid, it stopped
            // short of the caruncle, a twentieth of it in front of the closed lids), but each
            // of its points stops where it meets the lower lid (stop_at, below): the skin
            // farther from the eye's axis comes down in front of the lower lid's edge and lies
            // on its skin, the skin and strip nearer it on the lower lid's caruncle. (Turned on
            // with their column, the strip and the skin over it sank up to 1.6 mm into the
            // lower lid, and the light scattered under its skin showed as an orange-red line at
            // each inner corner.)
            if (std::isfinite(land)) turn[j] = lerp(land, std::max(land, turn[j]), tuck[j]);
        });
        closed = 0;
        for (int j = 0; j < n; ++j) closed = std::max(closed, turn[j]);
        for (int j = 0; j < n; ++j) weight[j] = closed > 0 ? turn[j] / closed : 0.0;
    }

    // Where the caruncle ends towards the white, the strip's nearest point in each of its
    // columns is moved along the strip onto that edge, so the triangles on either side meet
    // along it (classified as they stood, the pink edge was a staircase of 1-1.5 mm steps
    // across the rings). The edge reaches kCaruncleReach from the canthus at the canthus's
    // height and curves back towards the nose above and below, as the caruncle's rounded end
    // does. (After the blink's fit: the moved points turn with their columns.)
    dvec3 canthus(1e300, 0, 0);  // the medial canthus: the margin's outer edge nearest the nose
    for (int j = 0; j < n; ++j)
        if (pos[kOuterEdge][j].x < canthus.x) canthus = pos[kOuterEdge][j];
    const auto beyond_caruncle = [&](const dvec3& p) {  // > 0 on the white's side
        const double dy = p.y - canthus.y;
        return p.x - (canthus.x + kCaruncleReach - kCaruncleEdgeCurve * dy * dy);
    };
    for (int j = 0; j < n; ++j) {
        if (std::cos(2 * kPi * j / n) >= 0) continue;
        for (int k = 0; k < kOuterEdge; ++k) {
            const double ga = beyond_caruncle(pos[k][j]), gb = beyond_caruncle(pos[k + 1][j]);
            if (!(ga >= 0 && gb < 0)) continue;
            // The nearer end of the crossing segment moves, unless it is an edge of the strip.
            const int moved = (ga < -gb && k > 0) || k + 1 == kOuterEdge ? k : k + 1;
            if (moved == 0 || moved == kOuterEdge) break;
            const dvec3 from = pos[moved][j], to = pos[moved == k ? k + 1 : k][j];
            // Where the edge crosses the segment towards `to`: a few secant steps.
            double f = 0, g = beyond_caruncle(from);
            for (int it = 0; it < 4 && std::abs(g) > 1e-12; ++it) {
                const double h = 1e-3, g1 = beyond_caruncle(from + (f + h) * (to - from));
                f = std::clamp(f - g * h / (g1 - g), 0.0, 0.7);
                g = beyond_caruncle(from + f * (to - from));
            }
            pos[moved][j] = from + f * (to - from);
            break;
        }
    }

    // Vertices: left patch, then its mirror image.
    std::vector<std::vector<std::uint32_t>> left(static_cast<std::size_t>(rings)),
        right(static_cast<std::size_t>(rings));
    for (int side = 0; side < 2; ++side)
        for (int k = 0; k < rings; ++k)
            for (int j = 0; j < n; ++j) {
                const double t = 2 * kPi * j / n;
                VertexInfo vi;
                vi.origin = Origin::Eye;
                vi.ring = k;
                vi.around = t;
                vi.eye_side = side == 0 ? 1 : -1;
                const double off = ring_offset_[k];
                const double reach = 1 - smoothstep(0.06, kLidReach, off);  // the lid skin's share
                vi.lid_weight = weight[j] * reach;
                // Towards the inner corner an upper lid point that meets the lower lid stops
                // there, but the caruncle's strip turns at least as far as its tuck, with the
                // lower half of it (stopped on the lower lid at the medial canthus, the upper
                // half's points lay in front of it, a pink speck at each canthus).
                if (closed > 0 && std::sin(t) > 1e-9 && tuck[j] > 0)
                    vi.lid_weight = std::min(vi.lid_weight, reach * stop_at[k][j] / closed);
                if (closed > 0)
                    vi.lid_weight = std::max(vi.lid_weight, std::min(1.0, kCaruncleTuck / closed) *
                                                                tuck[j] * tuck_share(k));
                dvec3 p = pos[k][j];
                if (side == 1) p.x = -p.x;
                mesh.positions.push_back(p);
                mesh.info.push_back(vi);
                mesh.mirror.push_back(UINT32_MAX);
                (side == 0 ? left : right)[k].push_back(
                    static_cast<std::uint32_t>(mesh.positions.size() - 1));
            }
    for (int k = 0; k < rings; ++k)
        for (int j = 0; j < n; ++j) {
            mesh.mirror[left[k][j]] = right[k][j];
            mesh.mirror[right[k][j]] = left[k][j];
        }

    // The inner corner, where the fissure runs past the eyeball and the margin widens from the
    // lids' thickness into the corner's hollow, is the caruncle (skin-coloured, that hollow
    // read as a funnel of lid).
    std::vector<bool> caruncle(static_cast<std::size_t>(n), false);
    for (int j = 0; j < n; ++j) {
        const auto wide = [&](int i) {
            return glm::length(pos[kOuterEdge][i % n] - pos[0][i % n]) > kCaruncleWidth;
        };
        caruncle[j] = std::cos(2 * kPi * (j + 0.5) / n) < 0 && wide(j) && wide(j + 1);
    }
    // Only the part of the strip within kCaruncleReach of the canthus is the caruncle; the
    // rest, towards the white, is the margin's own skin (all of it pink, the caruncle spread
    // 6.5 mm along the lids from the canthus, a pink wedge in the fissure's inner third).
    // (Cut along the strip's rings instead, its pink was a thin rim round a flap of skin.)
    // Each of the strip's triangles goes by its centre, so the edge runs along the moved
    // points and the diagonals between them.
    const auto in_caruncle = [&](const std::array<std::uint32_t, 3>& tri) {
        const dvec3 c = (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]);
        return beyond_caruncle(c / 3.0) < 0;
    };
    std::vector<std::array<std::uint32_t, 3>> tris;
    std::vector<Part> parts;
    for (int k = 0; k + 1 < rings; ++k)
        for (int j = 0; j < n; ++j) {
            const std::uint32_t a = left[k][j], b = left[k][(j + 1) % n];
            const std::uint32_t c = left[k + 1][j], d = left[k + 1][(j + 1) % n];
            const bool strip = k < kOuterEdge;
            const Part outside = strip ? Part::Skin
                                       : part_of(0.25 * (mesh.positions[a] + mesh.positions[b] +
                                                         mesh.positions[c] + mesh.positions[d]));
            for (const std::array<std::uint32_t, 3>& h :
                 {std::array<std::uint32_t, 3>{a, c, d}, std::array<std::uint32_t, 3>{a, d, b}}) {
                tris.push_back(h);
                parts.push_back(strip && caruncle[j] && in_caruncle(h) ? Part::Caruncle : outside);
            }
        }

    // Zip the outer ring to the hole.
    for (const auto& tr : zip_loops(mesh, left[rings - 1], hole,
                                    [&](const dvec3& p) { return local_of(p).t; })) {
        tris.push_back(tr);
        parts.push_back(part_of(
            (mesh.positions[tr[0]] + mesh.positions[tr[1]] + mesh.positions[tr[2]]) / 3.0));
    }
    add_mirrored(mesh, tris, parts);
    return closed / kDeg;
}

}  // namespace yuz::headgen
