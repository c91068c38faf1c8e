// What a viewer sees inside the default head's mouth in the letter postures (issue 4): in the
// open vowels the upper incisors' edges show under the upper lip while the lower lip hides
// most of the lower teeth, as in real speech; and the tongue stays behind the lower incisors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/head_files.h"
#include "heads/mouth_view.h"

namespace yuz::test {
namespace {

Database* shipped_database() {
    static Database* db = [] {
        Diagnostics diags;
        return new Database(*load_database(default_head_dir() / ".." / ".." / "database", diags));
    }();
    return db;
}

struct MouthViewStates {
    static FaceState of(VisualClass c) {
        FaceState s;
        const Pose& p = shipped_database()->posture(c);
        add_pose(s, p);
        s.tongue = p.tongue;
        return s;
    }
};

class MouthView : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { head_ = new Head(load_head(default_head_dir())); }
    static void TearDownTestSuite() { delete head_; }
    static FaceState state_of(VisualClass c) { return MouthViewStates::of(c); }
    static FrontRayGrid front_view(const FaceState& s) {
        const glm::dvec3 edge(head_->teeth->incisor_point);
        return FrontRayGrid(pose(*head_, s), {-15.0, edge.y - 30.0}, {15.0, edge.y + 20.0});
    }
    // The heights of `part`'s enamel seen over the central incisors (1.5 to 3.5 mm off the
    // midline, where each central incisor is 8.5 mm wide; on the midline one looks between
    // them), one per column of rays.
    static std::vector<double> seen_heights(const FrontRayGrid& view, const std::string& part) {
        const double y = head_->teeth->incisor_point.y;
        std::vector<double> heights;
        for (double x : {-3.5, -2.5, -1.5, 1.5, 2.5, 3.5})
            heights.push_back(view.visible_height(x, y - 25, y + 15, part, "teeth"));
        return heights;
    }
    static double least_seen(const FrontRayGrid& view, const std::string& part) {
        const auto h = seen_heights(view, part);
        return *std::min_element(h.begin(), h.end());
    }
    static double most_seen(const FrontRayGrid& view, const std::string& part) {
        const auto h = seen_heights(view, part);
        return *std::max_element(h.begin(), h.end());
    }

    static std::string mouth_map(const FrontRayGrid& view) {
        const double y = head_->teeth->incisor_point.y;
        return view.map(-14, 14, 0.5, y - 20, y + 10, 0.5);
    }

    static Head* head_;
};
Head* MouthView::head_ = nullptr;

// Real speakers show a few millimetres of the upper incisors' edges in a, e and i; the lower
// lip covers the lower incisors all but their edges (and in f and v all of them).
TEST_F(MouthView, OpenPosturesShowTheUpperIncisorsEdgesAndHideMostOfTheLowerTeeth) {
    const struct {
        VisualClass c;
        double upper_at_least, lower_at_most;
    } vowels[] = {{VisualClass::A, 2.0, 2.5},
                  {VisualClass::EIY, 1.5, 1.5},
                  // f and v: the upper incisors rest on the lower lip, which hides the lower row.
                  {VisualClass::FV, 1.5, 0.0}};
    for (const auto& v : vowels) {
        const FrontRayGrid view = front_view(state_of(v.c));
        const double upper = least_seen(view, "teeth_upper");
        const double lower = most_seen(view, "teeth_lower");
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: upper incisors seen over %.1f mm, lower over %.1f mm\n%s",
                        visual_class_key(v.c), upper, lower, mouth_map(view).c_str());
        EXPECT_GE(upper, v.upper_at_least)
            << visual_class_key(v.c) << ": the upper lip covers the upper incisors";
        EXPECT_LE(lower, v.lower_at_most)
            << visual_class_key(v.c) << ": the lower lip leaves the lower teeth bare";
        EXPECT_GT(upper, lower) << visual_class_key(v.c);
    }
}

// The closed mouth shows no teeth: at most a glint through the 0.3 mm rest gap between the
// lips (HeadMeasures::lip_gap), which the lips' shading makes a dark line.
TEST_F(MouthView, ClosedLipsShowNoTeeth) {
    for (const FaceState& s : {FaceState{}, state_of(VisualClass::BMP)}) {
        const FrontRayGrid view = front_view(s);
        if (std::getenv("YUZ_TEST_VERBOSE")) std::printf("%s", mouth_map(view).c_str());
        EXPECT_LE(most_seen(view, "teeth_upper"), 0.45);
        EXPECT_LE(most_seen(view, "teeth_lower"), 0.45);
    }
}

// The incisors and canines of a row: three teeth from the midline out in each half (a row
// lists its left half's eight teeth, then the right half's), transformed by `to_head`.
std::vector<glm::dvec3> front_teeth(const TeethRow& row, const glm::mat4& to_head) {
    std::vector<glm::dvec3> out;
    for (std::size_t half : {std::size_t{0}, std::size_t{8}})
        for (std::size_t t = half; t < half + 3; ++t)
            for (std::size_t v = row.tooth_first_vertex[t]; v < row.tooth_first_vertex[t + 1]; ++v)
                out.emplace_back(to_head * glm::vec4(row.positions[v], 1.0f));
    return out;
}

std::vector<glm::dvec3> tongue_points(const PosedHead& posed, bool in_head) {
    std::vector<glm::dvec3> out;
    for (const auto& m : posed.meshes)
        if (m.part == "tongue")
            for (const auto& q : m.positions)
                out.emplace_back((in_head ? m.transform : glm::mat4(1.0f)) * glm::vec4(q, 1.0f));
    return out;
}

std::vector<std::pair<std::string, FaceState>> every_posture() {
    std::vector<std::pair<std::string, FaceState>> states{{"rest", FaceState{}}};
    for (int i = 0; i < kVisualClassCount; ++i) {
        const auto c = static_cast<VisualClass>(i);
        states.emplace_back(visual_class_key(c), MouthViewStates::of(c));
    }
    return states;
}

// The tongue's point furthest ahead of a row's front teeth (`worst` mm ahead of their lingual
// side, at `where`) must lie behind them; YUZ_TEST_VERBOSE prints every posture's margin.
void expect_tongue_behind(const std::string& posture, double worst, const glm::dvec3& where,
                          const char* row) {
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf(
            "%s: tongue %.2f mm ahead of the %s front teeth's lingual side at "
            "(%.1f, %.1f, %.1f)\n",
            posture.c_str(), worst, row, where.x, where.y, where.z);
    EXPECT_LT(worst, 0.0) << posture << ": the tongue at (" << where.x << ", " << where.y << ", "
                          << where.z << ") is in front of the " << row
                          << " front teeth's lingual side";
}

// The tongue lies behind the lower incisors and canines: at rest and in the vowels no point of
// it above their necks is in front of their lingual side's incisal third, and in no posture
// does it ride over their edges (within 2 mm above them; d, l and r raise the tip higher, to
// the upper incisors, which stand ahead of the lower ones). In o it once rode over them, a
// pink rim over the teeth. The tongue and the lower teeth both ride on the jaw, so they are
// compared in the jaw's frame.
TEST_F(MouthView, TheTongueStaysBehindTheLowerFrontTeeth) {
    const std::vector<glm::dvec3> front = front_teeth(head_->rest_teeth.lower, glm::mat4(1.0f));
    double top = -1e9, neck = 1e9;
    for (const auto& p : front) top = std::max(top, p.y), neck = std::min(neck, p.y);
    ASSERT_GT(top, head_->teeth->incisor_point.y - 5);
    const auto lingual_z = [&](double x) {  // the incisal third's rearmost point at x
        double z = 1e9;
        for (const auto& p : front)
            if (std::abs(p.x - x) < 1.2 && p.y > top - 3.5) z = std::min(z, p.z);
        return z;
    };
    for (const auto& [name, s] : every_posture()) {
        const bool vowel =
            name == "rest" || name == "a" || name == "e" || name == "o" || name == "u";
        double worst = -1e9;
        glm::dvec3 where{0.0};
        for (const glm::dvec3& p : tongue_points(pose(*head_, s), false)) {
            if (std::abs(p.x) > 13 || p.y < neck || (!vowel && p.y > top + 2)) continue;
            const double ahead = p.z - lingual_z(p.x);
            if (ahead > worst) worst = ahead, where = p;
        }
        expect_tongue_behind(name, worst, where, "lower");
    }
}

// Where d, l and r raise the tongue's tip to the upper incisors it stays behind them: no
// tongue point is in front of the upper incisors' and canines' lingual side at its height.
TEST_F(MouthView, TheTongueStaysBehindTheUpperFrontTeeth) {
    const std::vector<glm::dvec3> front = front_teeth(head_->rest_teeth.upper, glm::mat4(1.0f));
    const auto lingual_z = [&](double x, double y) {  // the rearmost tooth point about (x, y)
        double z = 1e9;
        for (const auto& p : front)
            if (std::abs(p.x - x) < 1.2 && std::abs(p.y - y) < 1.2) z = std::min(z, p.z);
        return z;
    };
    for (const auto& [name, s] : every_posture()) {
        double worst = -1e9;
        glm::dvec3 where{0.0};
        for (const glm::dvec3& p : tongue_points(pose(*head_, s), true)) {
            const double z = lingual_z(p.x, p.y);
            if (z < 1e8 && p.z - z > worst) worst = p.z - z, where = p;
        }
        expect_tongue_behind(name, worst, where, "upper");
    }
}

// No tooth shows through the skin beside the mouth: wherever a viewer in front sees a tooth or
// its gum, the face surface behind it along the same ray is the inner mouth (the cavity the
// tooth stands in), not the outer skin or the lips, which a tooth in front of them has come
// through. A dental arch widened to 60 mm at the molars once set the canines 1.8 mm further apart, and
// in u and o, where the horizontal Orbicularis Oris draws the corners in, their cusps came
// through the skin beside the corners, a pale speck at each.
TEST_F(MouthView, NoToothShowsThroughTheSkinBesideTheMouth) {
    const glm::dvec3 edge(head_->teeth->incisor_point);
    for (const auto& [name, s] : every_posture()) {
        const FrontRayGrid view(pose(*head_, s), {-36.0, edge.y - 24.0}, {36.0, edge.y + 16.0});
        int through = 0, teeth_seen = 0;
        glm::dvec3 where{0.0};
        std::string behind;
        for (double y = edge.y - 18; y <= edge.y + 10; y += 0.4)
            for (double x = -34; x <= 34; x += 0.4) {
                const SeenPoint seen = view.seen(x, y);
                if (seen.part != "teeth_upper" && seen.part != "teeth_lower") continue;
                ++teeth_seen;
                const SeenPoint face = view.first_of(x, y, "face");
                if (face.part.empty() || face.material == "inner_mouth") continue;
                if (through++ == 0) where = seen.at, behind = face.material;
            }
        if (std::getenv("YUZ_TEST_VERBOSE"))
            std::printf("%s: teeth seen by %d rays, %d of them in front of outer skin\n",
                        name.c_str(), teeth_seen, through);
        EXPECT_EQ(through, 0) << name << ": a tooth at (" << where.x << ", " << where.y << ", "
                              << where.z << ") stands in front of the face's " << behind;
    }
}

}  // namespace
}  // namespace yuz::test
