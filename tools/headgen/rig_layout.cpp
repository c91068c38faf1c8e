#include "rig_layout.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace yuz::headgen {

namespace {

constexpr double kCornerReach = 10.0;  // mm from the mouth's corner, where its jaw share ends
constexpr double kCornerReachAlongUpperLip = 6.0;  // the same, toward the midline above the line
constexpr double kIncisorsBelowLipLine = 2.0;      // the upper incisors' edge, mm

// The share of the jaw's turn the outer skin takes: all of it on the lower lip's middle and
// the chin, a third at the lip corners, fading over the cheeks, under the chin and up the ramus.
double outer_jaw_weight(const HeadShape& shape, const dvec3& p) {
    const double cx = shape.measures().mouth_half_width;
    const double ax = std::abs(p.x);
    const double dy = shape.stomion_y(ax) - p.y;  // > 0 below the line between the lips
    double w = 0;
    if (dy >= 0) {
        const double at_line = ax < cx ? 1.0 / 3.0 + 2.0 / 3.0 * (1 - (ax / cx) * (ax / cx))
                                       : 1.0 / 3.0 * (1 - smoothstep(0, 30, ax - cx));
        const double rate = lerp(9.0, 24.0, smoothstep(cx - 6, cx + 10, ax));
        w = lerp(at_line, 1.0, smoothstep(0, rate, dy));
    } else {
        // The corner's share ends 10 mm from it up and out over the cheek, but only 6 mm
        // along the upper lip towards the midline. Above the lip line a vertex with a jaw share
        // is tagged BOTH, so the lower lip's muscles (Depressor Labii Inferioris, Incisivus)
        // move it too, and the upper lip creased where that stopped: at 10 mm the border ran
        // across the upper lip 15 mm off the midline and a, e and f folded it there; at 6 mm
        // all round the skin creased 4 mm above the corner instead.
        const double dc = std::hypot(
            ax < cx ? (cx - ax) * kCornerReach / kCornerReachAlongUpperLip : ax - cx, dy);
        const double corner = 1.0 / 3.0 * std::exp(-(dc / 7.0) * (dc / 7.0)) *
                              smoothstep(kCornerReach, kCornerReach - 4.0, dc);
        const double cheek =
            ax > cx ? 1.0 / 3.0 * (1 - smoothstep(0, 12, -dy)) * (1 - smoothstep(0, 30, ax - cx))
                    : 0.0;
        w = std::max(corner, cheek);
    }
    // Up the ramus towards the condyles the skin stays; under the chin it follows the jaw line
    // and fades into the neck.
    w *= smoothstep(-5, 30, p.z);
    w *= 1 - smoothstep(0, 28, shape.jaw_line_y(p.z) - p.y);
    return std::clamp(w, 0.0, 1.0);
}

VertexRig vertex_rig(const HeadShape& shape, const dvec3& p, const VertexInfo& info) {
    VertexRig r;
    const double cx = shape.measures().mouth_half_width;
    const double s = std::sin(info.around);
    switch (info.origin) {
        case Origin::Eye:
            if (info.lid_weight > 0) {
                r.tag = "EYEBLINK";
                r.lid = info.eye_side > 0 ? 'L' : 'R';
                r.lid_weight = info.lid_weight;
            } else {
                r.tag = "UPPER";
            }
            return r;
        case Origin::Mouth:
        case Origin::LipLine: {
            if (std::abs(s) < 1e-9) {
                r.tag = "BOTH";
                r.jaw = 1.0 / 3.0;
            } else if (s > 0) {
                r.tag = "UPPER";
            } else {
                r.tag = "LOWER";
                const double ax = std::min(std::abs(p.x), cx) / cx;
                const double at_line = 1.0 / 3.0 + 2.0 / 3.0 * (1 - ax * ax);
                r.jaw = lerp(at_line, 1.0, smoothstep(0, 10, info.depth));
                // The deep throat barely follows the jaw.
                r.jaw *= 1 - 0.6 * smoothstep(60, 78, info.depth);
            }
            if (std::abs(p.x) > cx - 3.5 && std::abs(s) < 0.35 && info.depth < 6) r.tag = "BOTH";
            if (s > 0) {
                // The upper lip's edge by the corner follows the jaw as the skin beside it
                // does, and next to the corner's seam takes the seam's third. With none, the
                // seam's vertices were pulled 4 mm out of the upper lip and their slivers
                // crossed the skin: a red speck at each corner of an open mouth. The edge's
                // share fades out 3-4 mm from the corner (the skin's 6 mm along the upper
                // lip), so over the middle the edge stays UPPER, out of the lower lip's
                // muscles' reach. (It was cut off where the chart turns 20 degrees round the
                // corner, 0.6 mm from it: the edge's next vertices took none of the jaw's turn
                // while their neighbours took a third and the skin over them a quarter, and a
                // 12-degree jaw drew the triangles between them out into 6 mm slivers just
                // under the skin; laid out on lips 7 mm farther forward, they crossed it.)
                const double by_corner = smoothstep(cx - 4.0, cx - 3.0, std::abs(p.x));
                r.jaw = std::max(
                    outer_jaw_weight(shape, p) * (1 - smoothstep(0, 6, info.depth)) * by_corner,
                    1.0 / 3.0 * (1 - smoothstep(0, 0.35, s)));
                if (r.jaw > 1e-3) r.tag = "BOTH";
            }
            return r;
        }
        case Origin::Face:
            break;
    }
    r.jaw = outer_jaw_weight(shape, p);
    const double ax = std::abs(p.x);
    const double dy = shape.stomion_y(ax) - p.y;
    const bool near_corner = std::hypot(ax - cx, dy) < 4.5;
    if (near_corner)
        r.tag = "BOTH";
    else if (r.jaw > 1e-3)
        r.tag = (dy >= 0) ? "LOWER" : "BOTH";
    else if (p.z > -5 && p.y < 92 && p.y > -135)
        r.tag = "UPPER";
    else
        r.tag = "NONE";
    if (std::string(r.tag) == "NONE" || std::string(r.tag) == "UPPER") r.jaw = 0;
    return r;
}

// The muscles' points are set out on the base head; they move forward with the skin round
// the mouth and on the chin (HeadShape::advanced), so each keeps its depth under the skin.
MuscleSpec muscle(const HeadShape& shape, const std::string& name, dvec3 attachment,
                  dvec3 insertion, double zone, const std::string& tag, double reach = 1.4,
                  double start = 1.0) {
    attachment = shape.advanced(attachment);
    insertion = shape.advanced(insertion);
    MuscleSpec m;
    m.name = name;
    m.attachment = attachment;
    m.insertion = insertion;
    const double len = glm::length(insertion - attachment);
    m.fall_start = start * len;
    m.fall_finish = std::max(reach * len, len + 10.0);
    m.zone_degrees = zone;
    m.clamp = 1.0;
    m.tag = tag;
    return m;
}

dvec3 mirrored(dvec3 p) {
    return {-p.x, p.y, p.z};
}

}  // namespace

std::vector<MuscleSpec> default_muscles(const HeadShape& shape) {
    const double st = shape.measures().stomion_y;
    // Left side: attachments on bone beneath the skin, insertions in the skin.
    struct Pair {
        const char* name;
        dvec3 attachment, insertion;
        double zone;
        const char* tag;
        double reach;
        double start = 1.0;
        bool yields_to_blink = false;  // a lower lid's raiser: its eye's blink relaxes it
    };
    // Zygomatic Major's attachment lies on the cheekbone 2 mm under the skin: 12 mm deep, as
    // it was, its pull had a large inward part, and where its zone's outer edge (where the pull
    // stops) runs down the cheek 48-55 mm off the midline a smile bent that into a faint line
    // from beside the nose towards the jaw (12 degrees of new fold at HAPPINESS 10; now 4).
    // Levator Anguli Oris's, for the same reason, 3 mm under the skin instead of 7 (SMILE drew
    // a line 38 mm off the midline beside the nose: 10 degrees; now 7). The head's smooth
    // formula ends those fields without a kink (2.9 and 4.5 degrees), but pulls less in their
    // fall-off than the book's, so the mouth's muscles fall from their insertions instead of
    // from 90% of the way to them: falling from 90%, e spread the mouth 3 mm instead of 4 and
    // f showed 0.9 mm of the upper incisors, not 1.5. The brows' muscles still fall from 90%:
    // falling from the insertions, the raised brows' pull dropped off over 17 mm instead of 23
    // and folded the nose's root on the midline (7.1-7.9 degrees, not 5.4-6.6).
    const Pair pairs[] = {
        {"Zygomatic_Major", {58, -24, 62}, {27.5, st - 0.5, 73}, 40, "BOTH", 1.35},
        {"Depressor_Anguli_Oris", {36, -112, 62}, {26.5, st - 3, 73}, 35, "BOTH", 1.35},
        {"Frontalis_Inner", {13, 82, 80}, {14, 17, 96}, 30, "UPPER", 1.25, 0.9},
        {"Frontalis_Major", {30, 82, 76}, {30, 20, 94}, 30, "UPPER", 1.25, 0.9},
        {"Frontalis_Outer", {47, 76, 62}, {46, 17, 85}, 30, "UPPER", 1.25, 0.9},
        // Attached beside the eye's inner corner, not above it: from beside the nose's root
        // (11, 6) it pulled the skin under the corner up past the lower margin there, which
        // the blink turns and no muscle moves (80 degrees of new fold in DISGUST 10, a dark
        // notch at the caruncle's tip); its zone is 32 degrees, not 30, for the pull it lost.
        {"Levator_Labii_Alaeque_Nasi", {10.5, -2, 86}, {15, -48, 90}, 32, "UPPER", 1.3},
        {"Levator_Labii_Alaeque_Nasi_Inner", {7, 2, 87}, {9.5, -47, 95}, 25, "UPPER", 1.3},
        {"Corrugator_Supercilii", {9, 11, 90}, {26, 17, 93}, 35, "UPPER", 1.4, 0.9},
        {"Frontalis_Secondary", {22, 78, 82}, {23, 30, 97}, 30, "UPPER", 1.3, 0.9},
        {"Levator_Anguli_Oris", {21, -40, 84}, {25.5, st + 3, 75}, 35, "BOTH", 1.35},
        {"Depressor_Labii_Inferioris", {18, -106, 78}, {11, st - 8, 91}, 35, "LOWER", 1.35},
        {"Mentalis", {6, -90, 81}, {7, -104, 90}, 35, "LOWER", 1.6},
        {"Risorius", {58, -73, 30}, {27.5, st - 1, 73}, 30, "BOTH", 1.3},
        {"Zygomatic_Minor", {42, -19, 76}, {15, st + 8, 91}, 30, "UPPER", 1.35},
        {"Levator_Labii_Superioris", {24, -16, 84}, {10, st + 9, 93}, 30, "UPPER", 1.35},
    };
    std::vector<MuscleSpec> out;
    // A left muscle and its mirror image on the right.
    const auto add_pair = [&](const Pair& p) {
        const std::string n = p.name;
        out.push_back(
            muscle(shape, "L_" + n, p.attachment, p.insertion, p.zone, p.tag, p.reach, p.start));
        out.push_back(muscle(shape, "R_" + n, mirrored(p.attachment), mirrored(p.insertion), p.zone,
                             p.tag, p.reach, p.start));
        if (p.yields_to_blink) {
            out[out.size() - 2].yields_to_blink = "left";
            out.back().yields_to_blink = "right";
        }
    };
    for (const auto& p : pairs) add_pair(p);
    // Orbicularis Oris as the thesis's five linear muscles about the mouth's centre: two
    // horizontal, two vertical (zone 140, i.e. half-angle 70) and one along z. Where a zone's
    // edge or its fall-off's end cuts across the skin the field stops, and the steeper it stops
    // the sharper the fold it draws. The formula's field fades linearly to the edge of a zone
    // wider than 90 degrees but ends at its steepest on a narrower one, so the horizontal two
    // reach 120 degrees round from the corners' direction (over the midline, and past the
    // other corner) and fade from 70% of their length: at 40 degrees, fading from 90%, the
    // zones' edges drew straight creases up and out from the corners in o and u (38 degrees of
    // fold); at 100 the lower lip came to a point under the midline in u, at 110 the
    // philtrum's groove creased.
    const dvec3 c{0, st, 88};
    out.push_back(muscle(shape, "Orbicularis_Oris_Left", c, {25, st, 73}, 120, "BOTH", 1.6, 0.7));
    out.push_back(muscle(shape, "Orbicularis_Oris_Right", c, {-25, st, 73}, 120, "BOTH", 1.6, 0.7));
    out.push_back(muscle(shape, "Orbicularis_Oris_Upper", c, {0, st + 9, 94}, 70, "UPPER", 1.3));
    out.push_back(muscle(shape, "Orbicularis_Oris_Lower", c, {0, st - 10, 93}, 70, "LOWER", 1.3));
    // Protrusion pulls the lips towards a point in front of and a little below the mouth, over
    // a half-space, fading with distance from it all the way: its pull ends 47 mm from that
    // point, past the lips, the philtrum and the chin's top, gently enough not to crease the
    // skin there. With a 50-degree zone and its fall-off starting at 90% of its length, the
    // field's end drew a box round the lips in u (30 degrees of fold); the point below the
    // mouth keeps the nose's base farther from it than the upper lip (at 70 degrees and 46 mm
    // about the mouth's height it dragged the columella and the nose's tip down into a ridge).
    // Its smooth fall-off (cos^2) pulls the lips less than the book's cosine did over 47 mm, so
    // it reaches 51 mm: at 47, o brought the lips 2.3 mm forward, not 2.5; at 56, 3.5, and u's
    // lower lip came to a point under the midline.
    out.push_back(muscle(shape, "Orbicularis_Oris_Protrude", {0, st - 2, 125}, {0, st - 1, 94}, 90,
                         "BOTH", 1.65, 0.05));
    // Buccinator pulls the corners back along the cheek; Incisivus Labii Inferioris draws the
    // lower lip back and up under the upper incisors (f, v); its zone is 55 degrees, as at 40
    // it moved the lip too little to reach the teeth.
    add_pair({"Buccinator", {44, st - 1, 38}, {27, st, 73}, 30, "BOTH", 1.3});
    add_pair({"Incisivus_Labii_Inferioris", {8, st + 3, 80}, {8, st - 6, 93}, 55, "LOWER", 1.6});
    // Orbicularis Oculi's orbital part, which a genuine smile contracts: beside the eye's outer
    // corner its fibres run up and down, and they gather the skin there up and down into lines
    // fanning out from the corner (crow's feet). Here the skin is pulled towards a point on it
    // just outside the corner, its fall starting there, so past a few millimetres it is
    // squeezed across the pull (up and down) more than along it. The point lies on the skin
    // and the axis along it: with the point 1-2 mm under or in front of the skin, points
    // farther out lay nearer the axis and were pulled harder, and the skin was squeezed
    // mostly along x. 3 mm farther out the lines met in a pucker on the open skin; 8 mm farther
    // in, inside the corner, the skin by the corner was pulled off the lids and a red speck
    // opened there.
    add_pair({"Orbicularis_Oculi", {45, 0.7, 74.8}, {57, 0.7, 75.5}, 50, "UPPER", 2.2, 0.05});
    // Procerus, on the midline from the nasal bones up into the skin between the brows,
    // which a frown contracts with the Corrugators: it draws that skin down towards the
    // nose's root, its pull fading from 30% of the way up (its fall start) while still drawing
    // the skin towards its axis, so between the brows the skin is squeezed across (upright
    // lines) and stretched up and down. Without it the lowered brows pressed the skin
    // there down three times as much as the Corrugators drew it together, and a frown drew
    // lines across it. Its attachment lies 32 mm below its insertion so that the lines run
    // nearly parallel: 8 mm below, they fanned out of a pucker at the nose's root.
    out.push_back(muscle(shape, "Procerus", {0, -14, 88}, {0, 18, 102}, 40, "UPPER", 1.6, 0.3));
    // Orbicularis Oculi's palpebral part, which a genuine smile contracts with the orbital
    // part: it raises the lower lid over the eye. It pulls the lower margin up towards a point
    // over the eye, the margin at its fall start and the lid's skin and the cheek below in its
    // fall, so the margin moves most (1.4 mm at HAPPINESS 10) and the skin under it less; the
    // rig holds the margin off the eyeball as it slides up. Its zone stays lateral of the lid's
    // medial third (x under 25), whose margin the blink turns (EYEBLINK) and no muscle moves:
    // centred on the pupil with a 40-degree zone, it pulled the margin's moved half up over the
    // unmoved one there and turned triangles over. With its point under the skin's surface, as
    // first laid out, the lid's skin overtook the margin and folded over the iris.
    // A blink relaxes it: the upper lid closes onto the lower lid at rest, and closed onto a
    // raised one it ended behind its margin, whose top showed between the lids as a pale line.
    add_pair(
        {"Orbicularis_Oculi_Palpebral", {35, 12, 89}, {35, -6, 88}, 30, "UPPER", 2.0, 1.0, true});
    return out;
}

RigLayout layout_rig(const HeadShape& shape, const SkinBuild& skin) {
    RigLayout rig;
    const SkinMesh& m = skin.mesh;
    rig.vertices.resize(m.positions.size());
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        // Left side decides; the right copies its mirror image so the rig is symmetric.
        const std::size_t src = m.positions[v].x >= 0 ? v : m.mirror[v];
        rig.vertices[v] = vertex_rig(shape, m.positions[src], m.info[src]);
        if (src != v && rig.vertices[v].lid == 'L') rig.vertices[v].lid = 'R';
    }
    rig.muscles = default_muscles(shape);
    rig.jaw_pivot = shape.measures().jaw_pivot;
    rig.eye_center = shape.measures().eye_center;
    rig.lid_closed_degrees = skin.lid_closed_degrees;
    const double st = shape.measures().stomion_y;
    // The upper incisors' cutting edge 2 mm below the lip line, 5.5 mm behind the lips'
    // contact: the closed lips cover it (the lower lip over the edge, as in a relaxed closed
    // mouth), and once they part 2 mm of upper teeth show under the upper lip, as HEAD-NOTES'
    // 1-3 mm at rest (at 0.8 mm above the line the upper lip covered them in every open
    // posture but a, and the lower teeth showed instead).
    const double lips_contact_z =
        shape.advanced(shape.cast_in({0.0, st, 200.0}, {0.0, 0.0, -1.0})).z;
    rig.stomion = {0.0, st, lips_contact_z};
    rig.mouth_half_width = shape.measures().mouth_half_width;
    rig.incisor_point = {0.0, st - kIncisorsBelowLipLine, lips_contact_z - 5.5};
    // The origin and scale place the thesis's tongue (Figure A.4: 1.9 units front to back, 2.6
    // across, resting 3.1 below and 6.1 ahead of its origin; 44 mm wide and 32 long at 17 mm a
    // unit) with its tip 8 mm behind the upper incisors' edge and its top 4 mm below that edge
    // (6 below the lip line). The head's own rest tongue (asset_writer.cpp) keeps that frame
    // and is 40 mm wide at its back and 42.5 long, inside the lower dental arch.
    rig.tongue_scale = 17.0;
    const double tip_z = rig.incisor_point.z - 8.0;
    rig.tongue_origin = {0.0, rig.incisor_point.y - 4.0 + 2.6 * rig.tongue_scale,
                         tip_z - 8.0 * rig.tongue_scale};
    return rig;
}

}  // namespace yuz::headgen
