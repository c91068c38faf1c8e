// Muscles on the classic Parke-Waters face against displacements computed by hand from the
// formulas of SEED-NOTES (L_Zygomatic_Major: insertion (-1.57, -2.221, 7.82), attachment
// (-3.805, 0.868, 6.6), fall start 0.1, fall finish 4.8, zone 45 degrees, clamp 1).

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/error.h"

#include "face/head_loader.h"
#include "face/pose.h"

namespace yuz {
namespace {

const std::filesystem::path kClassic =
    std::filesystem::path(YUZ_SHARED_DIR) / "reference" / "parke-waters-face";

glm::vec3 moved(const Head& head, const PosedHead& posed, std::size_t node) {
    return posed.meshes[0].positions[node] - head.skin.positions[node];
}

void expect_near(glm::vec3 got, glm::dvec3 want, double tol = 1e-6) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

struct Case {
    MuscleFormula formula;
    glm::dvec3 near_axis;  // node 88 (-1.572, -2.217, 8.022): 2.73 deg off the axis, D = 4.065
    glm::dvec3 zone_edge;  // node 119 (-0.574, 0.252, 9.485): 43.79 deg, D = 4.375
};

class ClassicMuscle : public ::testing::TestWithParam<Case> {};

TEST_P(ClassicMuscle, MatchesHandComputedDisplacements) {
    const Case c = GetParam();
    const Head head = load_classic_head(kClassic, c.formula);
    FaceState state;
    state.muscles["L_Zygomatic_Major"] = 1.0;
    const PosedHead posed = pose(head, state);
    expect_near(moved(head, posed, 87), c.near_axis);
    expect_near(moved(head, posed, 118), c.zone_edge);
    // Node 26 (0, -4.564, 8.583) lies 1.38 degrees off the axis but 6.92 from the attachment,
    // beyond the fall finish; node 122 (0, 0.512, 9.855) is outside the 45-degree zone.
    expect_near(moved(head, posed, 25), {0, 0, 0}, 0);
    expect_near(moved(head, posed, 121), {0, 0, 0}, 0);

    // The contraction is clamped to the muscle's clamp (1.0).
    state.muscles["L_Zygomatic_Major"] = 3.0;
    expect_near(moved(head, pose(head, state), 87), c.near_axis);
    // Half the contraction, half the displacement.
    state.muscles["L_Zygomatic_Major"] = 0.5;
    expect_near(moved(head, pose(head, state), 87), c.near_axis * 0.5);
}

INSTANTIATE_TEST_SUITE_P(BothFormulas, ClassicMuscle,
                         ::testing::Values(Case{MuscleFormula::Waters1987,
                                                {-0.133398651, 0.184296838, -0.084949790},
                                                {-0.075440651, 0.014382990, -0.067361893}},
                                           Case{MuscleFormula::ParkeWaters1996,
                                                {-0.224006170, 0.309475609, -0.142649697},
                                                {-0.009565688, 0.001823728, -0.008541321}}));

TEST(Muscle, OnTheAxisMovesStraightTowardsTheAttachment) {
    Muscle m;
    m.attachment = {0, 0, 0};
    m.insertion = {0, 0, 10};
    m.fall_start = 2;
    m.fall_finish = 8;
    m.zone_degrees = 45;
    const glm::vec3 p(0, 0, 5);  // D = 5: r = cos((5 - 2) / 6 * pi/2) = cos(pi/4)
    m.formula = MuscleFormula::Waters1987;
    expect_near(muscle_displacement(m, p), {0, 0, -std::sqrt(0.5)});
    // Parke-Waters: (1/cos 45 - 1) * cos(pi/4) * (V1 - P) = (sqrt2 - 1) sqrt(1/2) * -5.
    m.formula = MuscleFormula::ParkeWaters1996;
    expect_near(muscle_displacement(m, p), {0, 0, -(std::sqrt(2.0) - 1) * std::sqrt(0.5) * 5});
    // Inside the fall start: Waters rises from zero at V1, Parke-Waters is flat.
    const glm::vec3 q(0, 0, 1);
    m.formula = MuscleFormula::Waters1987;
    expect_near(muscle_displacement(m, q), {0, 0, -std::cos(0.5 * 1.5707963267948966)});
    m.formula = MuscleFormula::ParkeWaters1996;
    expect_near(muscle_displacement(m, q), {0, 0, -(std::sqrt(2.0) - 1)});
    // At the fall finish and beyond, nothing.
    expect_near(muscle_displacement(m, {0, 0, 8.5f}), {0, 0, 0}, 0);
}

TEST(Muscle, ParkeWatersIsZeroOnTheZoneEdgeAndWatersIsNot) {
    Muscle m;
    m.insertion = {0, 0, 10};
    m.fall_start = 2;
    m.fall_finish = 8;
    m.zone_degrees = 45;
    const float d = 4;
    const glm::vec3 edge(d * std::sin(glm::radians(44.999f)), 0,
                         d * std::cos(glm::radians(44.999f)));
    m.formula = MuscleFormula::ParkeWaters1996;
    EXPECT_LT(glm::length(muscle_displacement(m, edge)), 1e-4);
    m.formula = MuscleFormula::Waters1987;
    // cos(45) * cos((4 - 2)/6 * pi/2) = 0.6124
    EXPECT_NEAR(glm::length(muscle_displacement(m, edge)), 0.6124, 1e-3);
}

TEST(Muscle, WideZonesOfOrbicularisOrisStillPull) {
    Muscle m;
    m.insertion = {0, 0, 10};
    m.fall_start = 1;
    m.fall_finish = 20;
    m.zone_degrees = 140;
    m.formula = MuscleFormula::ParkeWaters1996;
    // A node 100 degrees off the axis is inside a 140-degree zone and moves towards V1.
    const glm::vec3 p(5 * std::sin(glm::radians(100.0f)), 0, 5 * std::cos(glm::radians(100.0f)));
    const glm::vec3 d = muscle_displacement(m, p);
    EXPECT_LT(glm::dot(d, p), 0.0f);
    EXPECT_EQ(glm::length(muscle_displacement(m, {0, 0, -5})), 0.0f);  // 180 deg: outside
}

// How much the displacement's slope changes across s = 0 on the path `at(s)` (s in mm along
// it): the difference of its one-sided slopes, and the displacement's jump there.
struct Kink {
    double slope_change, jump;
};
template <class Path>
Kink kink_across(const Muscle& m, const Path& at) {
    const double h = 1e-3;
    const glm::dvec3 before(muscle_displacement(m, at(-h))), on(muscle_displacement(m, at(-1e-4))),
        after(muscle_displacement(m, at(h))), just_after(muscle_displacement(m, at(1e-4)));
    const glm::dvec3 left = (on - before) / h, right = (after - just_after) / h;
    return {glm::length(right - left), glm::length(just_after - on)};
}

Muscle test_muscle(MuscleFormula formula, float zone) {
    Muscle m;
    m.insertion = {0, 0, 10};
    m.fall_start = 2;
    m.fall_finish = 8;
    m.zone_degrees = zone;
    m.formula = formula;
    return m;
}

// A node `d` from V1, `degrees` off the axis.
glm::vec3 off_axis(double d, double degrees) {
    const double a = glm::radians(degrees);
    return glm::vec3(d * std::sin(a), 0, d * std::cos(a));
}

// Where a field stops with a kink the skin creases: a smile drew a line down each cheek where
// Zygomatic Major's zone ended. The smooth formula's displacement and its slope are continuous
// across the zone's edge, the fall start and the fall finish; the thesis's formulas' are not.
TEST(Muscle, TheSmoothFieldEndsWithoutAKink) {
    for (float zone : {40.0f, 70.0f, 120.0f}) {
        // Across the zone's edge 5 mm from V1, along the axis across the fall start and the
        // fall finish, and 30% of the zone off the axis across the finish.
        const auto edge = [zone](double s) { return off_axis(5, zone + glm::degrees(s / 5)); };
        const auto start = [](double s) { return off_axis(2 + s, 0); };
        const auto finish = [zone](double s) { return off_axis(8 + s, 0.3 * zone); };
        const Muscle smooth = test_muscle(MuscleFormula::Smooth, zone);
        for (const Kink k :
             {kink_across(smooth, edge), kink_across(smooth, start), kink_across(smooth, finish)}) {
            EXPECT_LT(k.jump, 1e-3) << zone;  // 0.2 micrometres apart
            EXPECT_LT(k.slope_change, 0.01) << zone;
        }
        // The measure sees the classic formulas' kinks: Parke-Waters's slope changes on the
        // zone's edge and at the finish, Waters's displacement jumps on the edge.
        const Muscle book = test_muscle(MuscleFormula::ParkeWaters1996, zone);
        EXPECT_GT(kink_across(book, edge).slope_change, 0.05) << zone;
        EXPECT_GT(kink_across(book, finish).slope_change, 0.2) << zone;
        const Muscle thesis = test_muscle(MuscleFormula::Waters1987, zone);
        EXPECT_GT(kink_across(thesis, edge).jump, 0.1) << zone;
        EXPECT_GT(kink_across(thesis, finish).slope_change, 0.1) << zone;
    }
}

// On the axis inside the fall start the smooth formula pulls as the Parke-Waters one, so a head
// tuned for that keeps its strengths; off the axis it pulls less towards the zone's edge.
TEST(Muscle, TheSmoothFieldPullsAsTheBooksOnTheAxis) {
    for (float zone : {30.0f, 70.0f, 120.0f}) {
        const glm::vec3 p = off_axis(1.5, 0);
        expect_near(
            muscle_displacement(test_muscle(MuscleFormula::Smooth, zone), p),
            glm::dvec3(muscle_displacement(test_muscle(MuscleFormula::ParkeWaters1996, zone), p)));
        // Three quarters of the way to the edge in cos(alpha): smoothstep(1/4) of the axis pull.
        const double cos_theta = std::cos(glm::radians(double(zone)));
        const double cos_alpha = cos_theta + 0.25 * (1 - cos_theta);
        const glm::vec3 q = off_axis(1.5, glm::degrees(std::acos(cos_alpha)));
        EXPECT_NEAR(glm::length(muscle_displacement(test_muscle(MuscleFormula::Smooth, zone), q)),
                    glm::length(muscle_displacement(test_muscle(MuscleFormula::Smooth, zone), p)) *
                        0.25 * 0.25 * 2.5,
                    1e-5)
            << zone;
    }
    // Halfway through the fall-off on the axis: cos^2(pi/4) = 1/2 of the pull (-A D).
    const Muscle m = test_muscle(MuscleFormula::Smooth, 45);
    expect_near(muscle_displacement(m, {0, 0, 5}), {0, 0, -(std::sqrt(2.0) - 1) * 0.5 * 5});
    EXPECT_EQ(parse_muscle_formula("smooth"), MuscleFormula::Smooth);
    EXPECT_EQ(muscle_formula_name(MuscleFormula::Smooth), "smooth");
}

TEST(Muscle, UnknownNamesAreErrorsUnlessLenient) {
    const Head head = load_classic_head(kClassic, MuscleFormula::ParkeWaters1996);
    FaceState state;
    state.muscles["No_Such_Muscle"] = 0.5;
    try {
        pose(head, state);
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("No_Such_Muscle"), std::string::npos);
    }
    PoseOptions lenient;
    lenient.lenient_muscles = true;
    EXPECT_EQ(pose(head, state, lenient).meshes[0].positions, pose(head, {}).meshes[0].positions);
    EXPECT_EQ(unknown_muscles(head, state), std::vector<std::string>{"No_Such_Muscle"});
}

}  // namespace
}  // namespace yuz
