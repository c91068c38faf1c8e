#include "head_shape.h"

#include <array>
#include <cmath>

namespace yuz::headgen {

namespace {

// How far the front of the face lies behind the midline profile at |x| = 0, 10, ... 70 mm, for
// rows of heights (mm above the eye centres). Forehead and cheekbones are broad, the mouth and
// chin ride on the curved dental arch. The chin is broad across its front (its rows, 100 and
// 115 mm under the eyes, fell 10 and 14.5 mm by 20 mm out, as they did: a narrow cone, and
// from the front the lower face ended in a V).
constexpr std::array<double, 11> kRecessRowsY = {80,  50,  20,  5,    -15, -35,
                                                 -55, -70, -85, -100, -115};
constexpr std::array<std::array<double, 8>, 11> kRecess = {{
    {0, 1.2, 4.5, 10, 18, 28, 41, 57},
    {0, 1.0, 3.8, 8.5, 15.5, 25, 38, 54},
    {0, 0.8, 3.0, 7.0, 13, 22, 34, 50},
    {0, 0.6, 2.4, 5.5, 10.5, 18, 29, 44},
    {0, 0.5, 2.0, 4.5, 8.0, 13.5, 22.5, 37},
    {0, 0.8, 3.2, 7.0, 12.5, 20.5, 32, 47},
    {0, 1.6, 5.8, 12.5, 20.5, 31, 45, 62},
    {0, 2.5, 9.5, 19, 28.5, 39, 53, 71},
    {0, 2.3, 8.7, 18, 28.5, 41, 57, 76},
    {0, 1.8, 7.5, 17, 29.5, 45, 66, 88},
    {0, 3.2, 12, 25, 41, 61, 83, 100},
}};

// mm, how much lower than the jaw's border the under-chin's middle reaches at the throat.
constexpr double kSubmentalDrop = 8.0;
// mm forward over the face's base profile (mouth_advance): the upper lip, the lower lip and
// the chin; the advance rises from under the nose's tip (y, mm) to the lip line.
constexpr double kUpperLipAdvance = 6.8, kLowerLipAdvance = 7.5, kChinAdvance = 7.0;
constexpr double kAdvanceFromY = -44, kAdvanceFullY = -70;
// mm: how far the line between the lips rises, a few millimetres out, over its middle (and
// how wide the middle's dip is, about its half-width), see stomion_y.
constexpr double kStomionWing = 0.7, kStomionDipHalf = 5.5;
// The white roll: a ridge of skin along the upper lip's vermilion border (lower along the
// lower one's), about 1.5 mm across, which catches a thin line of light and draws the lips'
// outline crisply; sampled by the mesh it stands 0.3-0.45 mm proud of the lip's profile.
constexpr double kWhiteRollUpper = 0.5, kWhiteRollLower = 0.25, kWhiteRollSigma = 0.6;
constexpr double kGlabella = 2.6;  // mm, the glabella's rise over the brows' line
constexpr double kCanthusDepth = 5.0;  // mm, the medial canthus's hollow
constexpr double kCanthusDent = 14.0;  // mm, the cranium's dent there
// The lateral canthus: around this direction from the eye's centre the skin dips onto a
// sphere this far out (1.2 mm off the 12 mm eyeball), fading out over 7 mm.
constexpr double kLateralCanthusRadius = 13.2;  // mm
const dvec3 kLateralCanthusDir{0.97, 0.02, 0.25};

// The left ala (nostril wing) in the front view: its centre (x, y in mm), how far it is turned
// (its lateral end lower), half its length and height, how far its dome stands out of the face
// and how deep the crease round it is. The crease beside its lateral end, at x = 17.2-17.5,
// puts the alar base 35 mm across, about the inner canthi's distance (HEAD-NOTES: 32-36 mm).
constexpr double kAlaX = 12.0, kAlaY = -45.8;
constexpr double kAlaTurn = 0.35;  // radians
constexpr double kAlaHalfLength = 4.9, kAlaHalfHeight = 4.2;
// (A dome 4.6 mm high left the alae small beside the tip.)
constexpr double kAlaHeight = 5.4, kAlaCreaseDepth = 1.4;

// The left nostril's hole (the right one is its mirror image), approximately millimetres
// outside it: a slim teardrop carved up into the nose's underside (which faces down, see
// face_front), its long axis turned 40 degrees from straight back so it points forwards and
// in towards the columella; narrow in front, round at its back by the alar base. Seen from the
// front it is foreshortened to a thin slit between the ala and the columella (a round 6 mm
// hole in an underside sloping 40 degrees, as it was, read as two dark holes under the nose).
double nostril_hole(const dvec3& q, double grow) {
    constexpr double kTurn = 0.70;  // radians
    const dvec3 c{7.2, -48.0, 95.4};
    const dvec3 along{-std::sin(kTurn), 0.0, std::cos(kTurn)};
    const dvec3 across{std::cos(kTurn), 0.0, std::sin(kTurn)};
    const dvec3 up = glm::cross(across, along);
    const dvec3 d = q - c;
    const double half_length = 5.2 * grow, height = 2.4 * grow;
    const double u = glm::dot(d, along) / half_length;
    const double half_width = 1.9 * grow * std::clamp(0.75 - 0.3 * u, 0.4, 1.05);
    const double v = glm::dot(d, across) / half_width, w = glm::dot(d, up) / height;
    return (std::sqrt(u * u + v * v + w * w) - 1.0) * std::min(half_width, height);
}

double recess_row(std::size_t row, double ax) {
    const double fx = std::clamp(ax / 10.0, 0.0, 7.0);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(fx), 6);
    const double t = fx - static_cast<double>(i);
    const auto& r = kRecess[row];
    // Cubic through neighbouring samples (Catmull-Rom), clamped at the ends.
    const double p0 = r[i == 0 ? 0 : i - 1], p1 = r[i], p2 = r[i + 1],
                 p3 = r[std::min<std::size_t>(i + 2, 7)];
    const double t2 = t * t, t3 = t2 * t;
    double v = 0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                      (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
    if (ax > 70) v += (ax - 70) * 2.0;
    return v;
}

double recess(double ax, double y) {
    // Catmull-Rom across the rows too, so the face has no flat bands between them.
    const std::size_t rows = kRecessRowsY.size();
    if (y >= kRecessRowsY.front()) return recess_row(0, ax);
    if (y <= kRecessRowsY.back()) return recess_row(rows - 1, ax);
    std::size_t i = 0;
    while (kRecessRowsY[i + 1] > y) ++i;
    const double t = (kRecessRowsY[i] - y) / (kRecessRowsY[i] - kRecessRowsY[i + 1]);
    const double p0 = recess_row(i == 0 ? 0 : i - 1, ax), p1 = recess_row(i, ax),
                 p2 = recess_row(i + 1, ax), p3 = recess_row(std::min(i + 2, rows - 1), ax);
    // Rows are unevenly spaced: scale the end tangents by the neighbouring spacing.
    const double h = kRecessRowsY[i] - kRecessRowsY[i + 1];
    const double h0 = i == 0 ? h : kRecessRowsY[i - 1] - kRecessRowsY[i];
    const double h2 = i + 2 < rows ? kRecessRowsY[i + 1] - kRecessRowsY[i + 2] : h;
    const double m1 = (p2 - p0) / (h0 + h) * h, m2 = (p3 - p1) / (h + h2) * h;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p1 + (t3 - 2 * t2 + t) * m1 + (-2 * t3 + 3 * t2) * p2 +
           (t3 - t2) * m2;
}

}  // namespace

HeadShape::HeadShape(const HeadMeasures& m)
    : m_(m),
      // Sagittal profile of the face without nose and lips: forehead, glabella, nasion,
      // maxilla, chin, the underside of the chin.
      midline_({{95, 68},     {80, 81},    {60, 91},    {40, 98.0}, {22, 99.6},   {12, 99.2},
                {5, 93.5},    {0, 90.5},   {-10, 89.2}, {-25, 89},  {-40, 90},    {-50, 91.8},
                {-60, 93.2},  {-70, 91.2}, {-82, 87.6}, {-89, 87},  {-97.5, 90.2}, {-104, 89},
                {-109, 84.5}, {-113, 77},  {-116, 64},  {-119, 48}, {-122, 30}}),
      // Side bound of the face: half-width at each height.
      // (The jaw a little broader than the first cut's, whose narrow chin made the face read
      // long: bigonial width about 104 mm.)
      half_width_({{90, 60},
                   {60, 70},
                   {30, 73},
                   {0, 72},
                   {-20, 71.5},
                   {-40, 68},
                   {-60, 63.5},
                   {-80, 57},
                   {-95, 53.5},
                   {-106, 47.5},
                   {-115, 37}}),
      // The root rises out of the nasion a few millimetres above the eyes' height, 94 mm out
      // at their height (emerging only below them, 91 mm out, as it did, the nose root was as
      // deep as the orbits' inner ends and a shelf ran under the brows from one to the other);
      // the tip rounder over its top.
      nose_ridge_({{10, 83},
                   {6, 89.2},
                   {3, 89.9},
                   {0, 90.5},
                   {-8, 94.6},
                   {-16, 98.9},
                   {-25, 102.8},
                   {-32, 105.4},
                   {-35, 106.6},
                   {-38.5, 108.0},
                   {-41.5, 109.5},
                   {-43.5, 110.0},
                   {-45.5, 108.5},
                   {-47.5, 103.0},
                   {-49.5, 96.0},
                   {-51, 92.0},
                   {-53, 84}}),
      // Narrow at the root, widening down the dorsum to the lobule (about 11.5 mm all the
      // way down, as it was, the nose read as a prism); under the lobule's widest part the tip
      // narrows between the alae, which bulge out beside it (14 mm at the alae's height, as it
      // was, the tip's sides ran out over the alae and the nose's base read as a wedge's).
      nose_half_width_({{6, 6.0},
                        {0, 6.4},
                        {-10, 9.0},
                        {-20, 10.6},
                        {-28, 12.0},
                        {-36, 13.8},
                        {-42, 15.0},
                        {-47, 11.2},
                        {-52, 10.5}}),
      // Lip relief over the height above the lip line (negative: the lower lip and chin). The
      // lower side of the crease between the lips is no steeper than the rays from the star
      // centre, so they reach into the crease from both sides.
      lip_profile_({{-18, 0},
                    {-14, 0.6},
                    {-11, 1.8},
                    {-9.5, 2.8},
                    {-6, 4.6},
                    {-3.2, 3.9},
                    {-2, 2.8},
                    {-1, 1.2},
                    {0, -0.3},
                    {0.8, 0.9},
                    {2, 2.6},
                    {3, 3.4},
                    {5, 3.7},
                    {7.3, 2.7},
                    {8, 2.8},
                    {10, 1.7},
                    {14, 0.6},
                    {20, 0}}) {}

double HeadShape::vermilion_top(double ax) const {
    // Highest at the Cupid's bow's peaks, about 5.5 mm each side of the midline under the
    // philtral columns, dipping 1.5 mm between them under the philtrum's groove and falling
    // towards the corners (a 0.9 mm dip 2 mm wide, as it was, only in the colour, left the
    // border from the front a plain arc).
    const double w = std::max(0.0, 1 - (ax / 26.8) * (ax / 26.8));
    return 7.6 * std::pow(w, 0.55) - 1.3 * std::exp(-(ax * ax) / 12.0);
}

double HeadShape::vermilion_bottom(double ax) const {
    return 9.6 * std::sqrt(std::max(0.0, 1 - (ax / 26.8) * (ax / 26.8)));
}

double HeadShape::white_roll_fade(double ax) const { return 1 - smoothstep(14, 23, ax); }

double HeadShape::mouth_advance(double ax, double y) const {
    // The lips and the chin ride on the dental arch and the mandible, which stand forward of
    // the face's base profile: on it, the lips lay 6.7 and 5.5 mm behind the line from the
    // nose's tip to the chin's front and the chin 12.3 mm behind the glabella (HEAD-NOTES,
    // Ricketts' E-line: about 4 and 2 mm, the chin a little behind the forehead), a receding
    // lower face. The advance rises from under the nose's tip to the lip line, a little more
    // over the lower lip (so it comes nearer the line than the upper one, without a step at
    // the crease) and a little less over the chin; across, it covers the lips' corners and
    // fades over the cheeks. Quintic steps, so no crease is drawn where one begins or ends.
    // (Rising on down to the lower lip, it tilted the upper lip forward under the philtrum,
    // where the edge of Orbicularis Oris's zone crosses it, and u creased there: 27 degrees.)
    const double st = m_.stomion_y;
    const double level = kUpperLipAdvance +
                         (kLowerLipAdvance - kUpperLipAdvance) * smootherstep(st - 1, st - 7, y) +
                         (kChinAdvance - kLowerLipAdvance) * smootherstep(st - 12, st - 26, y);
    return level * smootherstep(kAdvanceFromY, kAdvanceFullY, y) * (1 - smootherstep(22, 62, ax));
}

dvec3 HeadShape::advanced(const dvec3& p) const {
    // Only the face's front goes forward: under the chin the advance fades towards the throat
    // and inside the mouth towards its back, so the neck and the throat stay where they are.
    return {p.x, p.y, p.z + mouth_advance(std::abs(p.x), p.y) * smoothstep(55, 80, p.z)};
}

double HeadShape::stomion_y(double ax) const {
    // From the front the line between the lips is a shallow gull's wing: in the middle it dips
    // under the upper lip's tubercle, a few millimetres out it rises about half a millimetre
    // over that, and towards the corners it falls again, below the middle (a plain arc, as it
    // was, highest in the middle, read as a straight slot). The midline keeps its height.
    const double s = std::min(ax, m_.mouth_half_width + 6) / m_.mouth_half_width;
    // (Fading as (1 - s^2) only, the wing lifted the line 0.3 mm 19 mm out, and e creased the
    // upper lip over it: 32.8 degrees.)
    const double d = ax / kStomionDipHalf;
    const double wing =
        kStomionWing * (1 - std::exp(-d * d)) * std::pow(std::max(0.0, 1 - s * s), 2);
    return m_.stomion_y - 0.8 * s * s + wing;
}

double HeadShape::jaw_line_y(double z) const {
    // The chin's underside runs nearly level from the chin back to the throat, then the lower
    // border of the mandible rises to the jaw's angle (about 28 mm below the mouth's corners).
    // (Rising all the way from the chin, as it did, it met the neck in a V seen from the front.)
    // (The chin's underside 3 mm higher than it was: 47 mm below the lips, the lower face
    // read long; HEAD-NOTES' lower lip and chin are 40-45 mm.)
    return -98.0 - 16.0 * smoothstep(2, 50, z) - 3.0 * smoothstep(60, 95, z);
}

double HeadShape::face_front(double ax, double y) const {
    // The profile and the recess rows are smooth between their samples but only C1 at them,
    // and as they hold for every x, each sample left a crease straight across the face (the
    // one at the glabella, 12 mm above the eyes, showed as a band under the brows in every
    // render). Blurred over a few millimetres in y they bend smoothly.
    double z = 0;
    {
        constexpr double kSigma = 2.0;  // mm; taps 1 mm apart over two sigmas each side
        double wsum = 0;
        for (int k = -4; k <= 4; ++k) {
            const double w = std::exp(-0.5 * (k / kSigma) * (k / kSigma));
            const double yk = y + k;
            // The recess leaves the midline at a slope, a keel down the face that is faint
            // above the mouth but steep round the chin: there it starts level, rounding the
            // chin's front over a few millimetres. Under the nose, where the keel ran down
            // the philtrum's groove as a ridge, it is rounded only near the midline.
            const double e = 4.0 * smoothstep(-95, -108, yk);
            const double ep = 3.0 * smoothstep(-44, -50, yk) * (1 - smoothstep(-62, -68, yk));
            double axr = std::sqrt(ax * ax + e * e) - e;
            axr = axr * axr / std::sqrt(axr * axr + ep * ep + 1e-12);
            z += w * (midline_(yk) - recess(axr, yk));
            wsum += w;
        }
        z /= wsum;
    }

    // Brow ridge and the hollow of the eye socket (deeper above the eye than below it).
    // The ridge 1.6 mm high and spread over 6.5 mm, the socket's hollow reaching higher under
    // it, so the brow rounds into the upper lid's sulcus (a 2.2 mm ridge over 5 mm on a hollow
    // that began under it drew a ledge of shadow under the brows).
    z += 1.6 * bump2(ax - 29, y - 14, 15, 6.5);
    {
        const double dx = ax - m_.eye_center.x, dy = y - 3.5;
        z -= 9.5 * bump2(dx, dy, 14.5, dy > 0 ? 10.5 : 6.5);
        // The inner corner sits deep, close to the eyeball's medial side, where the skin turns
        // from the nose's side into the fissure: shallower, the fissure's inner end lay 7 mm
        // from the pupil's axis and an eye turned towards the nose hid its iris under the lid.
        z -= kCanthusDepth * bump2(dx + 11.0, y + 0.8, 4.5, 5.0);
    }
    // The glabella stands out between the brows, so the nasion under it lies 12 mm behind it
    // (HEAD-NOTES 10-15; it was 7).
    z += kGlabella * bump2(ax, y - 22, 9, 9);
    // The nose's root between the eyes: a soft rounded rise from the glabella's slope into
    // the dorsum, so the band under the brows is broken in the middle instead of running
    // across at one depth.
    z += 2.0 * bump2(ax, y - 5.5, 6.5, 5.5);
    // Cheekbones and the fullness of the cheeks; the nasolabial fold between cheek and lip.
    z += 3.0 * bump2(ax - 49, y + 19, 10, 8);
    z += 2.5 * bump2(ax - 37, y + 42, 12, 11);
    {
        // The lid-cheek junction: a soft groove under the lower lid from below the inner
        // canthus down and out to under the pupil (the tear trough, deepest), then up towards
        // the outer canthus, where it fades. It follows an arc round the eye 14-15 mm under its
        // centre; the cheek under it was one smooth slope from the lid to the lip, a mannequin's.
        const double dx = ax - 32.0, dy = y + 1.0;
        if (dy < 0) {
            const double r = std::sqrt((dx / 13.0) * (dx / 13.0) + (dy / 14.0) * (dy / 14.0));
            const double along = std::atan2(dx, -dy);  // radians, 0 under the eye, < 0 medially
            const double depth = 0.9 * smoothstep(-1.15, -0.8, along) *
                                 (1 - 0.6 * smoothstep(-0.4, 0.5, along)) *
                                 (1 - smoothstep(0.6, 1.2, along));
            const double d = (r - 1.0) * 13.5;
            z -= depth * std::exp(-0.5 * d * d / (2.2 * 2.2));
        }
        // Over it the lower lid's orbital part, full over the fat behind it, so the lid runs
        // down to the junction instead of into a trench just under its margin (without it,
        // 30 mm out the skin 3-4 mm under the margin lay 2.1-2.7 mm behind the line from the
        // lid to the cheek: a sunken eye; the cranium's union used to fill it). Kept low and
        // narrow: the lids' closing and their margins' shape follow the skin here.
        z += 1.2 * bump2(ax - 31, y + 10.5, 8, 3);
        // Under the junction the cheek's medial fullness (the fat over the maxilla), which the
        // cranium's union stood in for before as a smooth shelf over lid and cheek alike.
        // (Centred 4 mm higher it reached the lower lid and folded its margin.)
        z += 2.2 * bump2(ax - 24, y + 23, 10, 6.5);
        // The malar prominence under the outer eye, where the cheekbone's body faces forward
        // and catches the light, and the soft hollow under it in front of the masseter.
        z += 1.8 * bump2(ax - 43, y + 18, 8, 6.5);
        z -= 1.0 * bump2(ax - 47, y + 40, 7, 7);
    }
    {
        // Fold from beside the nose wing (17, -45) to beside the mouth corner (31, -74).
        const double ax0 = 17, y0 = -45, ax1 = 31, y1 = -74;
        const double lx = ax1 - ax0, ly = y1 - y0, len2 = lx * lx + ly * ly;
        const double t = std::clamp(((ax - ax0) * lx + (y - y0) * ly) / len2, 0.0, 1.0);
        const double dx = ax - (ax0 + t * lx), dy = y - (y0 + t * ly);
        const double d = std::sqrt(dx * dx + dy * dy);
        const double side = (dx * ly - dy * lx) > 0 ? 1.0 : -1.0;  // lateral of the fold
        // Soft at rest: a groove 0.7 mm deep and 2.6 mm wide (1.1 mm deep and 2 mm wide, as
        // it was, seen from three-quarters it drew creases beside the far ala down to the lip).
        z -= 0.7 * std::exp(-0.5 * d * d / 7.0) * std::sin(t * 3.14159265);
        if (side > 0)
            z += 0.8 * (1 - std::exp(-0.5 * d * d / 16.0)) * std::sin(t * 3.14159265) *
                 std::exp(-d / 25);
    }
    // Chin: a rounded mentalis pad.
    z += 1.5 * bump2(ax, y + 97, 11, 6);

    // Lips: relief over the height above the lip line, fading towards the corners; a crease at
    // the commissure continues the line between the lips a little past the corners.
    {
        // The lips are highest in the middle and thin out towards the corners.
        const double t = y - stomion_y(ax);
        const double fade = std::exp(-std::pow(ax / 23.0, 4));
        const double tall = 0.5 + 0.5 * std::exp(-(ax / 17.0) * (ax / 17.0));
        // The upper lip's relief is stretched so that its vermilion border (7.3 mm up the
        // profile, with the white roll over it) follows the Cupid's bow; the lower lip is
        // fuller in its middle than at its sides.
        const double upper_scale = std::max(vermilion_top(ax) / 7.3, 0.45);
        const double lower_full = 1 + 0.2 * std::exp(-(ax / 9.0) * (ax / 9.0));
        // Across, the lips are fullest in the middle and round back towards the corners, so
        // from three-quarters they have volume instead of running along the arch as a strip.
        const double round = 1 - 0.3 * smoothstep(4, 22, ax);
        z += fade * round * 0.85 *
             (t > 0 ? lip_profile_(t / upper_scale) : lower_full * lip_profile_(t / tall));
        // The tubercle: the upper vermilion's middle is fuller, a soft rise over the lip line.
        z += 0.55 * bump2(ax, t - 3.4, 3.2, 1.7);
        // The white roll along both vermilion borders, on the line the lips' colour ends at
        // (the skin's cut along it puts a row of vertices on its crest); it fades out towards
        // the corners, where the borders meet and the lips fold.
        {
            const double du = (t - vermilion_top(ax)) / kWhiteRollSigma;
            const double dl = (t + vermilion_bottom(ax)) / kWhiteRollSigma;
            z += white_roll_fade(ax) * (kWhiteRollUpper * std::exp(-0.5 * du * du) +
                          kWhiteRollLower * std::exp(-0.5 * dl * dl));
        }
        // The mentolabial sulcus: a soft hollow under the lower lip before the chin.
        z -= 0.6 * bump2(ax, t + 16.5, 11.0, 2.6);
        // The philtrum: two soft columns from the columella's base down to the cupid's bow's
        // peaks, closer together at the top, with the shallow groove between them (0.6 mm
        // columns with no groove hardly showed under the nose).
        const double column_x = lerp(5.2, 3.6, smoothstep(8, 19, t));
        const double philtrum = smoothstep(6, 9, t) * (1 - smoothstep(18, 22, t));
        // (Columns 1.6 mm wide beside a groove 1.8 mm wide, and still 2.3 mm wide, drew, seen
        // from three-quarters, creases down from the nose to the lip.)
        z += (0.75 * bump2(ax - column_x, t - 13, 3.0, 5.5) - 0.45 * bump2(ax, t - 13, 2.2, 6)) *
             philtrum;
        z -= 1.4 * std::exp(-(t * t) / 0.8) * (1 - smoothstep(23, 31, ax)) * (1 - fade);
    }

    // The nose: a ridge over the maxilla with a rounded cross-section, and the alae.
    {
        const double ridge = nose_ridge_(y);
        const double hw = nose_half_width_(y);
        const double u = std::min(ax / hw, 1.0);
        // The lobule over the nostrils is fuller across than the bridge, and ends below in an
        // underside that faces down: with the bridge's rounded section all the way down, the
        // nose's underside beside the columella sloped 40 degrees and a camera in front saw
        // the nostrils in it nearly face on.
        // The dorsum's section is rounded over its top, 5-6 mm in radius: (1 - u^2)^2 alone,
        // as it was, bends at its top twice as sharply as a parabola through its foot, a ridge
        // 3 mm in radius that the light drew as a prism's edge; times (1 + 1.5 u^2) it bends
        // half as sharply as the parabola and falls as steeply at the sides.
        // The lobule's rounder section takes over from 26 mm under the eyes (from 36, as it
        // did, the bridge's section ran on down to the tip, a wedge seen from the front).
        const double lobule = smoothstep(-26, -43, y);
        // Down the bridge each sidewall rolls into the cheek and the inner canthus over a
        // broad concave foot, reaching out to 1.5 times the nose's half-width (the bridge's
        // section ended at the half-width 2 mm under the face, and the union rounding its
        // foot was 2 mm across: two flat walls on the cheeks, each drawn as a dark line).
        // (1 - w^2)^6 (1 + 4.6 w^2) bends at its top about as the old section did and is
        // steepest as far out, so the nose looks as wide, then comes down to the cheek's level
        // in slope and curvature over 5-6 mm (a fuller shoulder and a gentler wall, tried
        // first, made the bridge a tube).
        const double uu = u * u, u4 = uu * uu;
        // (Between the eyes, where the root stands only a few millimetres out, the foot is
        // narrower, so the root stays narrow; over the lobule, wider, so the section there
        // bends at its top as before.)
        const double wide = lerp(lerp(1.15, 1.5, smoothstep(2, -10, y)), 1.7, lobule);
        const double w = std::min(ax / (wide * hw), 1.0), ww = w * w;
        const double bridge = std::pow(1 - ww, 6) * (1 + 4.6 * ww);
        const double section = lerp(bridge, (1 - u4) * (1 - u4), lobule);
        const double base = z;
        const double underside = lerp(1.0, smoothstep(-50.6, -47.6, y), smoothstep(1.5, 4.5, ax));
        // Over the lobule the nose stands out of a face 2 mm behind the base (its underside
        // turns under into it); down the bridge it rises straight out of the cheeks.
        // (Between the eyes too the root rises out of a face 2 mm behind it and is rounded
        // into it, so it stands out of the band under the brows.)
        const double sunk = std::max(lobule, smoothstep(-6, 2, y));
        const double sink = 2.0 * sunk;
        double nose = base - sink + (ridge - base + sink) * section * underside;
        // The tip: the two domes of the alar cartilages side by side, a faint cleft between
        // them (one round lobule, as it was, read as a ball on the end of the nose).
        const double tip = bump2(ax - 4.3, y + 43.5, 2.9, 3.4) - 0.5 * bump2(ax, y + 43.5, 1.5, 3.0);
        nose += 1.2 * tip * underside;
        // Below the nose the ridge's last height (84 mm) stood out of every part of the face
        // behind it near the midline: under the chin, as a nub hanging below it.
        if (y > -60) z = lerp(nose, smax(z, nose, 2.0), sunk);
        // The ala: a wing longer than tall, its lateral end lower (where it joins the cheek),
        // domed across so it bulges out beside the tip's base, and ringed over its top and
        // side by the alar crease, which parts it from the nose's side above and from the
        // cheek beside it and curves up round it (a flat-topped wing with a 0.3 mm groove, as
        // it was, left the nose's sides plain slopes from the front: a wedge).
        const double dx = ax - kAlaX, dy = y - kAlaY;
        const double ca = std::cos(kAlaTurn), sa = std::sin(kAlaTurn);
        const double ex = (dx * ca + dy * sa) / kAlaHalfLength,
                     ey = (-dx * sa + dy * ca) / kAlaHalfHeight;
        const double q = 1 - ex * ex - ey * ey;
        // sqrt of a softened max(q, 0): round over the top, steep at the rim, but not so
        // steep that the rays from the star centre which place the skin graze it.
        const double soft_q = 0.5 * (q + std::sqrt(q * q + 0.02));
        const double ala = base - 0.8 + kAlaHeight * std::pow(soft_q, 0.65);
        z = smax(z, ala, 0.8);
        // The crease: a groove just outside the rim, over the top and the lateral end (below,
        // the ala turns under into the nostril's sill and has no crease).
        const double rim = std::sqrt(ex * ex + ey * ey);
        const double crease = std::exp(-0.5 * std::pow((rim - 1.1) / 0.16, 2)) *
                              smoothstep(-0.75, -0.2, ey + 0.35 * ex) * smoothstep(-1.0, -0.5, ex);
        // Deeper round the ala's lateral end, where it meets the cheek: the alar groove that
        // shows from the front beside the wing.
        z -= (kAlaCreaseDepth + 0.7 * smoothstep(0.0, 0.8, ex)) * crease;
    }
    return z;
}

double HeadShape::face_solid(const dvec3& p) const {
    const double ax = std::abs(p.x);
    double f = p.z - face_front(ax, p.y);
    const double w = half_width_(p.y);
    // (At the midline the bound lies farther out: 105 mm, as it was everywhere, it clipped
    // the nose's tip flat and pulled the glabella back.)
    const double zc = 15, dd = 90 + 14 * std::exp(-(ax / 16) * (ax / 16));
    const double e = std::sqrt((ax / w) * (ax / w) + ((p.z - zc) / dd) * ((p.z - zc) / dd));
    f = smax(f, (e - 1.0) * w, 8.0);
    const double z_back = lerp(-100.0, 2.0, smoothstep(-25, -45, p.y));
    f = smax(f, z_back - p.z, 10.0);
    f = smax(f, p.y - 85.0, 10.0);
    // (Rounded over 6 mm, the jaw's lower border met the narrower neck without an edge the
    // light could draw.)
    // Under the chin's middle the soft floor of the mouth hangs lower towards the throat, so
    // the under-chin line falls from the chin back to the neck (level, as it was, it met the
    // neck's front at a right angle: a mannequin's cervicomental angle, HEAD-NOTES-style
    // faces have 105-120 degrees).
    const double submental =
        kSubmentalDrop * smoothstep(82, 40, p.z) * (1 - smoothstep(28, 48, ax));
    f = smax(f, jaw_line_y(p.z) - submental - p.y, 4.0);
    return f;
}

double HeadShape::neck_solid(const dvec3& p) const {
    // An elliptic column whose front leans forward from the collar up to the throat (10
    // degrees), as a neck carrying the head in front of the shoulders does. (The front leaned
    // the other way, back from the collar up to a throat 35 mm in front of the ear canals, and
    // met the under-chin at a right angle.)
    const double t = smoothstep(-130, -200, p.y);
    // The trapezius, towards the shoulders: 130 mm across 8 mm over the collar (115, as it
    // was, the column ran down nearly straight into it).
    const double flare = smoothstep(-150, -205, p.y);
    const double z_front = 45.0 + 0.17 * (p.y + 120.0) + 3.0 * flare;
    const double zc = lerp(-15.0, -9.0, t);
    // The nape 16 mm farther back than it was: 107 mm deep and 93 across, the neck was 310 mm
    // round, thin (an adult man's is 370-400 mm, a woman's about 330); then 338-342 with the
    // nape 10 mm back, now about 347-353. Its width just under the jaw is held inside the jaw's
    // angles, below, so the extra girth is depth, which the profile shows.
    const double z_back = zc - lerp(66.0, 68.0, t) - 3.0 * flare;
    // Behind the ears the column is as broad as the skull's base (the mastoids); under the jaw
    // it narrows to about 100 mm, inside the jaw's angles (102 mm apart), so seen from the front
    // the neck comes out from under the jaw and the jaw's lower border throws a shadow on it
    // (116 mm wide there, it was a column as broad as the jaw, a mannequin's). Below, it
    // broadens steadily, as the sternocleidomastoids take it out towards the collarbones, to 110
    // mm 45 mm under the chin (it narrowed to 94 mm there and then flared into the trapezius: a
    // pedestal, pinched in under the jaw).
    const double top = smoothstep(-112, -70, p.y);
    // In front of its widest part the section narrows to the throat more steeply than an
    // ellipse (a superellipse's exponent falls from 2 to 1.6), so the throat reaches forward
    // while the neck's sides under the jaw's angles stay where they were.
    const double rz = p.z > zc ? z_front - zc : zc - z_back;
    const double rx = lerp(48.5, 55.0, top) + 12.0 * smoothstep(-125, -190, p.y) + 10.0 * flare;
    const double ex = p.x / rx, ez = (p.z - zc) / rz;
    const double n = lerp(2.0, 1.6, smoothstep(0.0, 0.8, ez));
    double f = (std::pow(std::pow(std::abs(ex), n) + std::pow(std::abs(ez), n), 1.0 / n) - 1.0) *
               std::min(rx, rz);
    // The sternocleidomastoids: a ridge each side from behind the ear down and forwards
    // towards the breastbone, fading out before the front of the throat (where the rays that
    // place the skin graze it and a ridge would hide skin behind it from them).
    {
        const double s = clamp01((p.y + 75.0) / -110.0);
        const double along = std::atan2(ez, std::abs(ex));  // 0 at the side, pi/2 in front
        const double centre = lerp(-0.25, 0.85, s);
        const double r = 0.5 * (rx + rz);
        const double d = r * (along - centre);
        const double height = 1.8 * smoothstep(0.0, 0.2, s) * (1 - smoothstep(0.55, 1.0, s));
        f -= height * std::exp(-0.5 * d * d / (9.0 * 9.0));
    }
    // A modest Adam's apple on the front of the throat, about 28 mm under the under-chin's
    // fold; its upper flank no steeper than the rays from the star centre that place the skin.
    f -= 2.6 * bump2(p.x, p.y + 150.0, 7.0, 7.5) * smoothstep(0.6, 0.95, ez);
    f = smax(f, -200.0 - p.y, 8.0);  // the collar line: a flat cap with a rounded edge
    f = smax(f, p.y + 30.0, 20.0);
    return f;
}

double HeadShape::lid_radius_at(double dx) const {
    const double u = std::min(std::abs(dx) / 13.0, 1.0);
    return m_.lid_radius - 2.4 * u * u;
}

double HeadShape::value(const dvec3& p) const {
    double f = ellipsoid(p, {0, 22, 2}, {77.5, 93, 97});
    // The cranium's front stands out of the face beside the nose: dented there, it leaves the
    // eyes' inner corners as deep as the face makes them (filled, the fissure's inner end lay
    // 7 mm from the pupil's axis and an eye turned towards the nose hid its iris).
    f += kCanthusDent * bump2(std::abs(p.x) - 20.0, p.y + 1.0, 6.0, 5.5);
    f = smin(f, ellipsoid(p, {0, -2, -38}, {63, 62, 60}), 10.0);
    // Between the eyes, below the glabella, the face alone shapes the bridge of the nose: there
    // the cranium stood 5 mm in front of the profile's nasion, so the nasion lay only 5 mm
    // behind the glabella, and where the face took over from it, 12 mm above the eyes, it
    // left a band straight across under the brows.
    // Under the eyes, beside the nose and over the cheeks the face alone shapes the skin too:
    // there the cranium stood within a few millimetres of the face, and their union (12 mm
    // round) filled every hollow the face drew (the lid-cheek junction, the sidewall's roll
    // into the cheek) and laid a smooth shelf 2-3.5 mm thick from the nose to the cheekbone,
    // with a groove along the nose's foot where the cut beside the nose root ended.
    {
        const double ax = std::abs(p.x);
        const double nose_root =
            smoothstep(22, 10, p.y) * smoothstep(-30, -15, p.y) * smoothstep(14, 6, ax);
        const double cheek = smoothstep(-5.5, -13, p.y) * smoothstep(-48, -34, p.y) *
                             smoothstep(52, 40, ax) * smoothstep(3, 9, ax);
        // (From 5.5 mm under the eyes down: from 4, it moved the lower lids' margins and the
        // closed lids no longer quite covered the caruncles.)
        // (Joined as a smooth "either", not a max, whose crease where the two met drew a
        // step beside the nose under the inner canthi.)
        const double w = 1 - (1 - nose_root) * (1 - cheek);
        const double behind = lerp(4.0, 12.0, cheek);
        if (w > 0) f = lerp(f, smax(f, p.z - (face_front(ax, p.y) - behind), 4.0), w);
    }
    f = smin(f, face_solid(p), 12.0);
    // (A 16 mm fillet between neck and jaw filled the hollow under the jaw's angle, and the
    // jaw read broad and heavy under the ears; 9 mm still softened the jaw's lower border.)
    f = smin(f, neck_solid(p), 7.0);
    const dvec3 e{m_.eye_center.x, m_.eye_center.y, m_.eye_center.z};
    const dvec3 q{std::abs(p.x), p.y, p.z};
    f = smin(f, glm::length(q - e) - lid_radius_at(q.x - e.x), 2.5);
    // The lateral canthus: where the lids meet, the skin dips in onto the eyeball, so the two
    // margins close in a tight corner against it (the face stood 3 mm off the eyeball there,
    // and the fissure ended in a funnel of lid margin that read as a pale wedge).
    {
        const dvec3 d = q - e;
        const dvec3 corner = kLateralCanthusRadius * glm::normalize(kLateralCanthusDir);
        const double w = 1 - smoothstep(0.0, 7.0, glm::length(d - corner));
        if (w > 0) f = lerp(f, glm::length(d) - kLateralCanthusRadius, w);
    }
    // Nostrils: carved up into the nose from below.
    f = smax(f, -nostril_hole(q, 1.0), 1.0);
    return f;
}

dvec3 HeadShape::cast(const dvec3& dir) const {
    const dvec3 o = m_.star_center;
    double t0 = 0, t = 0;
    double f = value(o);
    while (f < 0 && t < 500) {
        t0 = t;
        t += std::clamp(-0.45 * f, 0.15, 3.0);
        f = value(o + t * dir);
    }
    double a = t0, b = t;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (a + b);
        (value(o + mid * dir) < 0 ? a : b) = mid;
    }
    return o + 0.5 * (a + b) * dir;
}

dvec3 HeadShape::cast_in(const dvec3& origin, const dvec3& dir) const {
    double t0 = 0, t = 0;
    double f = value(origin);
    while (f > 0 && t < 500) {
        t0 = t;
        t += std::clamp(0.45 * f, 0.1, 3.0);
        f = value(origin + t * dir);
    }
    double a = t0, b = t;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (a + b);
        (value(origin + mid * dir) > 0 ? a : b) = mid;
    }
    return origin + 0.5 * (a + b) * dir;
}

double HeadShape::lips_field(const dvec3& p) const {
    // Millimetres outside the vermilion, roughly: above the upper border, below the lower one;
    // the two borders meet at the corners, and past them the field keeps growing.
    const double ax = std::abs(p.x);
    const double t = p.y - stomion_y(ax);
    const double past_corner = std::max(0.0, ax - 26.8);
    const double upper = vermilion_top(ax) - past_corner;
    const double lower = vermilion_bottom(ax) - past_corner;
    double f = std::max(t - upper, -lower - t);
    // The back of the head and the inner mouth are never lips.
    f = std::max(f, 70.0 - p.z);
    return f;
}

double HeadShape::eyebrow_field(const dvec3& p) const {
    // A band over the brow ridge, tallest near its medial head, with a rounded head and a tail
    // that thins to a point.
    const double ax = std::abs(p.x);
    // Its lower edge stays above the lids (which only blinks move), so raised brows do not
    // stretch it down onto them.
    const double centre = 17.5 + 5.0 * std::exp(-std::pow((ax - 37) / 15.0, 2)) - 0.06 * (ax - 11);
    // (Each triangle takes the region its centre is in, so a band down to about a triangle's
    // width stays whole; thinner than that it would break into dots.)
    double half = lerp(3.2, 1.6, smoothstep(14, 50, ax));
    if (ax < 14) half *= 1 - std::pow((14 - ax) / 3.5, 2);
    if (ax > 50) {
        // The tail thins to a blunt point.
        const double u = (ax - 50) / 5.0;
        half *= 1 - 0.6 * u * u;
    }
    double f = std::abs(p.y - centre) - half;
    f = std::max(f, 60.0 - p.z);
    return f;
}

double HeadShape::nostril_field(const dvec3& p) const {
    const dvec3 q{std::abs(p.x), p.y, p.z};
    // Just past the hole's rim, so the alae and the columella around it keep the skin's colour.
    return nostril_hole(q, 1.08);
}

}  // namespace yuz::headgen
