#include "database/pose.h"

#include <gtest/gtest.h>

namespace yuz {

TEST(Pose, LevelArithmeticIsTheThesisWorkedExample) {
    // 7.1.2: 0.3 at the lowest level, 1.3 at the highest: level 4 contracts to 0.7.
    LevelDefinition def;
    def.low.muscles["M"] = 0.3;
    def.high.muscles["M"] = 1.3;
    def.high.jaw_degrees = 2.0;
    EXPECT_NEAR(pose_at_level(def, 4).muscles.at("M"), 0.7, 1e-12);
    EXPECT_NEAR(pose_at_level(def, 10).muscles.at("M"), 1.3, 1e-12);
    EXPECT_NEAR(pose_at_level(def, 1).muscles.at("M"), 0.4, 1e-12);
    EXPECT_NEAR(pose_at_level(def, 5).jaw_degrees, 1.0, 1e-12);
}

TEST(Pose, MusclesOnOneSideOnlyCountAsZeroOnTheOther) {
    LevelDefinition def;
    def.high.muscles["H"] = 1.0;
    def.low.muscles["L"] = 0.5;
    const Pose p = pose_at_level(def, 3);
    EXPECT_NEAR(p.muscles.at("H"), 0.3, 1e-12);
    EXPECT_NEAR(p.muscles.at("L"), 0.35, 1e-12);
}

TEST(Pose, AddPoseSums) {
    FaceState s;
    Pose a;
    a.muscles["M"] = 0.25;
    a.jaw_degrees = 4;
    add_pose(s, a);
    add_pose(s, a, 2.0);
    EXPECT_DOUBLE_EQ(s.muscles.at("M"), 0.75);
    EXPECT_DOUBLE_EQ(s.jaw_degrees, 12);
}

}  // namespace yuz
