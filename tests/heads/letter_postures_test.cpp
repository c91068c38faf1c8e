// The letter postures of the database on the default head do what a viewer reads in them
// (issue 4): f and v tuck the lower lip under the upper incisors' edge, d t n and l raise the
// tongue's tip to the ridge behind the upper incisors, o and u round the lips (corners drawn to
// the midline) and push them forward, a opens, e spreads, and no two classes look the same.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_folds.h"
#include "heads/skin_rays.h"

namespace yuz::test {
namespace {

std::vector<glm::dvec3> part_points(const PosedHead& posed, const std::string& part) {
    return part_surface(posed, part).positions;
}

// What one sees of a mouth, in millimetres.
struct MouthLook {
    double opening = 0;      // between the lips on the midline
    double width = 0;        // corner to corner
    double protrusion = 0;   // the lips' front on the midline
    double lower_front = 0;  // the lower lip's front on the midline
    double tongue_tip_y = 0;
    double tongue_to_teeth = 0;  // nearest tongue vertex to an upper tooth vertex
};

class LetterPostures : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        attr_ = new std::vector<AttrLine>(read_attributes(default_head_dir() / "skin.attr"));
    }
    static void TearDownTestSuite() {
        delete attr_;
    }
    static FaceState state_of(VisualClass c) {
        FaceState s;
        const Pose& p = default_database().posture(c);
        add_pose(s, p);
        s.tongue = p.tongue;
        return s;
    }
    static double stomion() { return default_head().stomion.value().y; }

    static MouthLook look(const FaceState& s) {
        const PosedHead posed = pose(default_head(), s);
        const auto face = part_points(posed, "face");
        MouthLook m;
        double upper = 1e9, lower = -1e9, front = -1e9, lower_front = -1e9;
        for (std::size_t v = 0; v < face.size(); ++v) {
            const glm::dvec3& p = face[v];
            if (p.z < 60 || std::abs(p.y - stomion()) > 30) continue;
            const std::string& tag = (*attr_)[v].tag;
            if (std::abs(p.x) < 1.0 && p.z > 70 && p.y < stomion() + 12) {
                if (tag == "UPPER") upper = std::min(upper, p.y);
                if (tag == "LOWER") lower = std::max(lower, p.y);
                if (p.y > stomion() - 12) front = std::max(front, p.z);
                if (tag == "LOWER" && p.y > stomion() - 25)
                    lower_front = std::max(lower_front, p.z);
            }
        }
        m.opening = upper - lower;
        m.width = 2 * face[corner_vertex()].x;
        m.protrusion = front;
        m.lower_front = lower_front;
        const auto tongue = part_points(posed, "tongue");
        const auto teeth = part_points(posed, "teeth_upper");
        m.tongue_tip_y = -1e9;
        m.tongue_to_teeth = 1e9;
        for (const auto& t : tongue) {
            m.tongue_tip_y = std::max(m.tongue_tip_y, t.y);
            for (const auto& u : teeth)
                m.tongue_to_teeth = std::min(m.tongue_to_teeth, glm::length(t - u));
        }
        return m;
    }
    // The left corner of the mouth: at rest, the outermost skin vertex where the lips meet.
    static std::size_t corner_vertex() {
        const glm::dvec3 corner{25.0, stomion() - 0.8, 0.0};  // the generator's cheilion
        std::size_t best = 0;
        double best_z = -1e9;
        for (std::size_t v = 0; v < default_head().skin.positions.size(); ++v) {
            const glm::dvec3 p(default_head().skin.positions[v]);
            if (std::hypot(p.x - corner.x, p.y - corner.y) < 1.5 && p.z > best_z)
                best = v, best_z = p.z;
        }
        return best;
    }

    static std::vector<AttrLine>* attr_;
};
std::vector<AttrLine>* LetterPostures::attr_ = nullptr;

TEST_F(LetterPostures, FAndVTuckTheLowerLipUnderTheUpperIncisorsEdge) {
    const PosedHead posed = pose(default_head(), state_of(VisualClass::FV));
    const auto face = part_points(posed, "face");
    const glm::dvec3 edge(default_head().teeth->incisor_point);
    // On the midline, the lower lip's skin within 3 mm of the edge's depth: its top must reach
    // the edge from below (the teeth rest on the lip), and the lip's front must stay in front
    // of the edge (the lip is under the teeth, not behind them).
    double top = -1e9, front = -1e9;
    for (std::size_t v = 0; v < face.size(); ++v) {
        const glm::dvec3& p = face[v];
        if ((*attr_)[v].tag != "LOWER" || std::abs(p.x) > 1.0 || p.y < edge.y - 15) continue;
        front = std::max(front, p.z);
        if (std::abs(p.z - edge.z) < 3.0) top = std::max(top, p.y);
    }
    EXPECT_GT(top, edge.y - 1.5) << "the lower lip stays below the upper incisors' edge";
    EXPECT_LT(top, edge.y + 4.0) << "the lower lip rises in front of the upper teeth";
    EXPECT_GT(front, edge.z + 1.0) << "the lower lip is behind the teeth, not under them";
    // And the upper lip lifts off: the upper incisors' edge is not covered from the front.
    double upper_low = 1e9;
    for (std::size_t v = 0; v < face.size(); ++v) {
        const glm::dvec3& p = face[v];
        if ((*attr_)[v].tag == "UPPER" && std::abs(p.x) < 1.0 && p.z > edge.z && p.y > edge.y - 6)
            upper_low = std::min(upper_low, p.y);
    }
    EXPECT_GT(upper_low, edge.y - 0.5) << "the upper lip hides the teeth's edge";
}

// The upper lip's lower edge x mm off the midline, over either side.
double upper_lip_edge(const std::vector<glm::dvec3>& face, const std::vector<AttrLine>& attr,
                      double stomion, double x) {
    double edge = 1e9;
    for (std::size_t v = 0; v < face.size(); ++v) {
        const glm::dvec3& p = face[v];
        if (attr[v].tag == "UPPER" && std::abs(std::abs(p.x) - x) < 1.0 && p.z > 65 &&
            std::abs(p.y - stomion) < 10)
            edge = std::min(edge, p.y);
    }
    return edge;
}

// f and v's mouth line, the upper lip's lower edge over the teeth, falls from 8 to 22 mm off
// the midline no more than 0.3 mm further than at rest: the lip lifted off the teeth in the
// middle but not at the sides once fell 1.5 mm there (0.6 at rest), a mouth turned down.
TEST_F(LetterPostures, FAndVKeepTheMouthLineLevelToTheCorners) {
    const auto fall = [&](const std::vector<glm::dvec3>& face) {
        return upper_lip_edge(face, *attr_, stomion(), 8) -
               upper_lip_edge(face, *attr_, stomion(), 22);
    };
    const double rest = fall(part_points(pose(default_head(), FaceState{}), "face"));
    const double f = fall(part_points(pose(default_head(), state_of(VisualClass::FV)), "face"));
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("f: the upper lip's edge falls %.2f mm from 8 to 22 mm out (rest %.2f)\n", f,
                    rest);
    EXPECT_LT(f, rest + 0.3) << "f's mouth turns down at the corners";
}

// Over the skin above the lip line (from y_lo mm above it to under the nose, x_lo to x_hi mm
// off the midline).
double sharpest_new_fold_on_upper_lip(const Head& head, const PosedHead& posed, double stomion,
                                      double x_lo, double x_hi, double y_lo,
                                      glm::dvec3* where = nullptr) {
    const auto inside = [&](const glm::dvec3& p, std::size_t, std::size_t) {
        const double ax = std::abs(p.x);
        return p.z >= 60 && ax >= x_lo && ax <= x_hi && p.y >= stomion + y_lo &&
               p.y <= stomion + 15;
    };
    return sharpest_new_fold(head, posed, inside, where);
}

// f and v draw the lower lip up; the upper lip above it lifts smoothly, without the crease
// the lower lip's muscles once made 15-16 mm off the midline (they moved the corner's vertices
// tagged for both lips but not their neighbours, tagged for the upper one); and the skin above
// the corners (3 mm and more over the line; the commissure itself folds) does not crease where
// the corner's share of the jaw ends (44 degrees in e when it ended 6 mm above the corner).
TEST_F(LetterPostures, FAndVLeaveTheUpperLipWithoutACrease) {
    const double rest =
        sharpest_new_fold_on_upper_lip(default_head(), pose(default_head(), FaceState{}), stomion(), 0, 21, 1);
    EXPECT_LT(rest, 1e-6);
    for (VisualClass c : {VisualClass::FV, VisualClass::A, VisualClass::EIY}) {
        glm::dvec3 at{0.0};
        const double fold = sharpest_new_fold_on_upper_lip(default_head(), pose(default_head(), state_of(c)),
                                                           stomion(), 0, 21, 1, &at);
        glm::dvec3 corner_at{0.0};
        const double corner = sharpest_new_fold_on_upper_lip(default_head(), pose(default_head(), state_of(c)),
                                                             stomion(), 21, 32, 3, &corner_at);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf(
                "%s: sharpest new fold above the corners %.1f degrees at (%.1f %.1f %.1f)\n",
                visual_class_key(c), corner, corner_at.x, corner_at.y, corner_at.z);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: sharpest new fold on the upper lip %.1f degrees at (%.1f %.1f %.1f)\n",
                        visual_class_key(c), fold, at.x, at.y, at.z);
        EXPECT_LT(fold, 25.0) << visual_class_key(c) << ": the upper lip creases";
        EXPECT_LT(corner, 30.0) << visual_class_key(c) << ": the skin creases above the corners";
    }
}

// Whether segment pq crosses triangle abc (Moller-Trumbore).
bool segment_crosses(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a,
                     const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 d = q - p, e1 = b - a, e2 = c - a, h = glm::cross(d, e2);
    const double det = glm::dot(e1, h);
    if (std::abs(det) < 1e-14) return false;
    const glm::dvec3 s = p - a;
    const double u = glm::dot(s, h) / det;
    if (u < 0 || u > 1) return false;
    const glm::dvec3 qv = glm::cross(s, e1);
    const double v = glm::dot(d, qv) / det;
    if (v < 0 || u + v > 1) return false;
    const double t = glm::dot(e2, qv) / det;
    return t >= 0 && t <= 1;
}

// How many of the lips' and the inner mouth's triangles within 8 mm of a mouth corner cross
// the skin's there: each crossing is a red speck of lip or mouth seen through the skin.
std::size_t lips_through_skin_at_corners(const PosedHead& posed, double stomion) {
    const PosedMesh* face = &posed_mesh(posed, "face");
    std::vector<std::size_t> skin, inner;
    for (std::size_t t = 0; t < face->triangles.size(); ++t) {
        const glm::dvec3 p(face->reference[face->triangles[t].x]);
        if (std::abs(std::abs(p.x) - 25.0) > 8 || std::abs(p.y - stomion) > 8 || p.z < 55) continue;
        const std::string& name = posed.materials[face->triangle_material[t]].name;
        (name == "skin" ? skin : inner).push_back(t);
    }
    const auto corner = [&](std::size_t t, int k) {
        return glm::dvec3(face->positions[face->triangles[t][k]]);
    };
    std::size_t crossings = 0;
    for (std::size_t a : skin)
        for (std::size_t b : inner) {
            bool shares = false;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    shares |= face->triangles[a][i] == face->triangles[b][j];
            if (shares) continue;
            bool cross = false;
            for (int k = 0; k < 3 && !cross; ++k)
                cross = segment_crosses(corner(a, k), corner(a, (k + 1) % 3), corner(b, 0),
                                        corner(b, 1), corner(b, 2)) ||
                        segment_crosses(corner(b, k), corner(b, (k + 1) % 3), corner(a, 0),
                                        corner(a, 1), corner(a, 2));
            crossings += cross;
        }
    return crossings;
}

// An open mouth's corners stay skin outside and lip inside: the corner's seam, where the two
// lips meet, once took a third of the jaw's turn while the upper lip's edge beside it took none,
// and its slivers crossed the skin (a red speck at each corner in every open posture).
TEST_F(LetterPostures, OpenMouthCornersKeepTheLipsInsideTheSkin) {
    for (VisualClass c : {VisualClass::A, VisualClass::EIY, VisualClass::HKG, VisualClass::OO,
                          VisualClass::UU, VisualClass::CCJ}) {
        const std::size_t n = lips_through_skin_at_corners(pose(default_head(), state_of(c)), stomion());
        EXPECT_EQ(n, 0u) << visual_class_key(c) << ": lip triangles cross the skin at the corners";
    }
}

// Below the lower lip the tongue and the lower teeth stay behind the chin's skin: looking
// straight at the face, a tongue or tooth vertex lower than the lower lip's top at its side of
// the mouth meets skin in front of it. Rounding u once drew the chin's skin back past the
// tongue's sides (a pink speck under each half of the lower lip).
TEST_F(LetterPostures, TheTongueAndTeethStayBehindTheChin) {
    for (int i = 0; i < kVisualClassCount; ++i) {
        const auto c = static_cast<VisualClass>(i);
        const PosedHead posed = pose(default_head(), state_of(c));
        const PartSurface surface = part_surface(posed, "face");
        const std::vector<glm::dvec3>& face = surface.positions;
        const AxisRays ahead(face, surface.triangles, 2, +1);
        // The lower lip's top across the mouth, in 1 mm columns.
        std::map<int, double> lip_top;
        for (std::size_t v = 0; v < face.size(); ++v) {
            const glm::dvec3& p = face[v];
            if ((*attr_)[v].tag != "LOWER" || p.z < 60 || std::abs(p.y - stomion()) > 25) continue;
            const int col = static_cast<int>(std::lround(p.x));
            const auto it = lip_top.find(col);
            if (it == lip_top.end() || p.y > it->second) lip_top[col] = p.y;
        }
        std::size_t seen = 0;
        glm::dvec3 example{0.0};
        for (const char* part : {"tongue", "teeth_lower"})
            for (const glm::dvec3& q : part_points(posed, part)) {
                const auto it = lip_top.find(static_cast<int>(std::lround(q.x)));
                if (it == lip_top.end() || q.y > it->second - 3.0) continue;
                if (ahead.crossings(q) == 0) ++seen, example = q;
            }
        EXPECT_EQ(seen, 0u) << visual_class_key(c)
                            << ": tongue or teeth in front of the chin, e.g. (" << example.x << ", "
                            << example.y << ", " << example.z << ")";
    }
}

TEST_F(LetterPostures, DTNAndLRaiseTheTongueTipBehindTheUpperIncisors) {
    const glm::dvec3 edge(default_head().teeth->incisor_point);
    for (VisualClass c : {VisualClass::DTN, VisualClass::L}) {
        const MouthLook m = look(state_of(c));
        std::printf("%s: the tongue comes to %.1f mm from the upper teeth\n",
                    visual_class_key(c), m.tongue_to_teeth);
        EXPECT_LT(m.tongue_to_teeth, 3.0) << visual_class_key(c);
        EXPECT_GT(m.tongue_tip_y, edge.y + 1.0) << visual_class_key(c) << ": the tip stays low";
    }
    // At rest the tongue lies on the floor of the mouth, well away from the upper teeth.
    const MouthLook rest = look(FaceState{});
    EXPECT_GT(rest.tongue_to_teeth, 4.0);
}

// o and u round the lips and push them forward; the skin around them (from the lips' border
// out over the cheeks, up to the nose's base and down the chin) follows without a crease: the
// edges of the rounding muscles' zones once showed as straight folds up and out from the
// corners and, in u, as a box outline round the lips (u 31 degrees; o 24, where the jaw's
// share of the cheek stepped along the lip line beside the corners). The commissures fold, and
// so does the nose's base where the pushed-out upper lip meets it, so neither is measured.
TEST_F(LetterPostures, OAndUBlendTheRoundedLipsIntoTheCheeksAndChin) {
    const std::uint32_t skin = *default_head().material_index("skin");
    const glm::dvec3 corner(default_head().skin.positions[corner_vertex()]);
    const auto around_mouth = [&](const glm::dvec3& p, std::size_t t0, std::size_t t1) {
        if (default_head().skin.triangle_material[t0] != skin || default_head().skin.triangle_material[t1] != skin)
            return false;
        if (std::hypot(std::abs(p.x) - corner.x, p.y - corner.y) < 5) return false;
        return p.z >= 55 && std::abs(p.x) <= 45 && p.y >= stomion() - 40 && p.y <= stomion() + 18;
    };
    for (VisualClass c : {VisualClass::OO, VisualClass::UU}) {
        glm::dvec3 at{0.0};
        const double fold = sharpest_new_fold(default_head(), pose(default_head(), state_of(c)), around_mouth, &at);
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: sharpest new fold around the mouth %.1f degrees at (%.1f %.1f %.1f)\n",
                        visual_class_key(c), fold, at.x, at.y, at.z);
        EXPECT_LT(fold, 25.0) << visual_class_key(c) << ": the skin round the lips creases";
    }
}

TEST_F(LetterPostures, OAndURoundAndProtrudeTheLips) {
    const MouthLook rest = look(FaceState{});
    for (VisualClass c : {VisualClass::OO, VisualClass::UU}) {
        const MouthLook m = look(state_of(c));
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf(
                "%s look: width %.1f (rest %.1f), protrusion %.1f (rest %.1f), opening %.1f\n",
                visual_class_key(c), m.width, rest.width, m.protrusion, rest.protrusion, m.opening);
        EXPECT_LT(m.width, rest.width - 8.0) << visual_class_key(c) << ": corners not drawn in";
        EXPECT_GT(m.protrusion, rest.protrusion + 2.5) << visual_class_key(c) << ": not forward";
        EXPECT_GT(m.opening, 2.0) << visual_class_key(c) << ": the rounded lips are closed";
    }
    EXPECT_LT(look(state_of(VisualClass::UU)).width, look(state_of(VisualClass::OO)).width)
        << "u is rounder than o";
}

TEST_F(LetterPostures, AOpensAndESpreads) {
    const MouthLook rest = look(FaceState{});
    const MouthLook a = look(state_of(VisualClass::A));
    const MouthLook e = look(state_of(VisualClass::EIY));
    EXPECT_GT(a.opening, 10.0);
    EXPECT_GT(e.width, rest.width + 4.0);
    EXPECT_GT(e.opening, 2.0);
    EXPECT_LT(e.opening, a.opening - 5.0);
}

TEST_F(LetterPostures, NoTwoClassesLookTheSame) {
    std::vector<std::pair<VisualClass, MouthLook>> looks;
    for (int i = 0; i < kVisualClassCount; ++i) {
        const auto c = static_cast<VisualClass>(i);
        looks.emplace_back(c, look(state_of(c)));
    }
    for (std::size_t i = 0; i < looks.size(); ++i)
        for (std::size_t j = i + 1; j < looks.size(); ++j) {
            const MouthLook& p = looks[i].second;
            const MouthLook& q = looks[j].second;
            // The largest difference in what one sees: the opening, the width, how far forward
            // the lips or the lower lip are, or where the tongue's tip is.
            const double d = std::max({std::abs(p.opening - q.opening), std::abs(p.width - q.width),
                                       std::abs(p.protrusion - q.protrusion),
                                       std::abs(p.lower_front - q.lower_front),
                                       std::abs(p.tongue_tip_y - q.tongue_tip_y)});
            EXPECT_GT(d, 1.5) << visual_class_key(looks[i].first) << " and "
                              << visual_class_key(looks[j].first) << " look alike";
        }
}

}  // namespace
}  // namespace yuz::test
