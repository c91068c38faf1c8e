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
