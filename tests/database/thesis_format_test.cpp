#include "database/thesis_format.h"

#include <gtest/gtest.h>

#include "database/database.h"

namespace yuz {

namespace {

std::vector<std::string> muscles() {
    Diagnostics d;
    return *load_muscle_list(std::filesystem::path(YUZ_SOURCE_DIR) / "data/database/muscles.toml",
                             d);
}

// Figure A.4 with the three contractions the scan lost restored (SEED-NOTES): 30 zeros, then
// the two horizontal Orbicularis Oris at 0.5, the upper vertical 0.2, the lower 0.1, protrusion 0.
const char* kFigureA4 = R"(a
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.5 0.5 0.2 0.1 0.0 -8.0
0.0 -3.1 6.1
1.30 0.0 0.5 0.85 0.4
1.25 0.0 0.5 0.6 0.4
1.18 0.0 0.5 0.45 0.4
1.08 0.0 0.0 0.0 0.4
)";

// Figure A.4 exactly as the scan prints it: 27 zeros, so 32 contractions.
const char* kFigureA4Scanned = R"(a
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.5 0.2 0.1 0.0 -8.0
0.0 -3.1 6.1
1.30 0.0 0.5 0.85 0.4
1.25 0.0 0.5 0.6 0.4
1.18 0.0 0.5 0.45 0.4
1.08 0.0 0.0 0.0 0.4
)";

// Figure A.5 as printed.
const char* kFigureA5 = R"(HAPPINESS
0.5 0.5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0
1.0 1.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0
0.0 0.0 0.0 0.0 0.0
0.0 -2.000
)";

}  // namespace

TEST(ThesisFormat, FigureA4Letter) {
    Diagnostics d;
    const auto letters = read_thesis_letters(kFigureA4, "letters.dat", muscles(), d);
    ASSERT_EQ(letters.size(), 1u);
    EXPECT_TRUE(d.items().empty());
    const auto& a = letters[0];
    EXPECT_EQ(a.letter, Letter::a);
    EXPECT_EQ(a.pose.jaw_degrees, 8.0);  // -8.0 in the file: 8 degrees down
    EXPECT_EQ(a.pose.muscles.at("Orbicularis_Oris_Left"), 0.5);
    EXPECT_EQ(a.pose.muscles.at("Orbicularis_Oris_Right"), 0.5);
    EXPECT_EQ(a.pose.muscles.at("Orbicularis_Oris_Upper"), 0.2);
    EXPECT_EQ(a.pose.muscles.at("Orbicularis_Oris_Lower"), 0.1);
    EXPECT_EQ(a.pose.muscles.at("Orbicularis_Oris_Protrude"), 0.0);
    EXPECT_EQ(a.pose.muscles.at("L_Zygomatic_Major"), 0.0);
    EXPECT_EQ(a.pose.muscles.count("L_Buccinator"), 0u);  // beyond the thesis's 35
    ASSERT_TRUE(a.pose.tongue);
    EXPECT_EQ(a.pose.tongue->base, (std::array<double, 3>{0.0, -3.1, 6.1}));
    EXPECT_EQ(a.pose.tongue->sections[0], (TongueSection{1.30, 0.0, 0.5, 0.85, 0.4}));
    EXPECT_EQ(a.pose.tongue->sections[3], (TongueSection{1.08, 0.0, 0.0, 0.0, 0.4}));
}

TEST(ThesisFormat, TheScannedFigureA4IsShortOfThreeContractions) {
    Diagnostics d;
    EXPECT_TRUE(read_thesis_letters(kFigureA4Scanned, "letters.dat", muscles(), d).empty());
    ASSERT_EQ(d.error_count(), 1u);
    EXPECT_EQ(d.items()[0].str(),
              "letters.dat:1:1: error: letter 'a' has 56 numbers; a letter has 59 (35 muscle "
              "contractions, the jaw angle, the tongue base x y z and 4 tongue sections of 5)");
}

TEST(ThesisFormat, SeveralLettersInOneFile) {
    Diagnostics d;
    std::string two = std::string(kFigureA4) + kFigureA4;
    two[two.find("a", 10)] = 'S';
    const auto letters = read_thesis_letters(two, "letters.dat", muscles(), d);
    ASSERT_EQ(letters.size(), 2u);
    EXPECT_EQ(letters[1].letter, Letter::ss);
    EXPECT_EQ(letters[1].loc.line, 11);
}

TEST(ThesisFormat, FigureA5Expression) {
    Diagnostics d;
    const auto ex = read_thesis_expressions(kFigureA5, "expressions.dat", muscles(), d);
    ASSERT_EQ(ex.size(), 1u);
    EXPECT_TRUE(d.items().empty());
    EXPECT_EQ(ex[0].name, "HAPPINESS");
    const auto& def = ex[0].definition;
    EXPECT_EQ(def.low.muscles.at("L_Zygomatic_Major"), 0.5);
    EXPECT_EQ(def.low.muscles.at("R_Zygomatic_Major"), 0.5);
    EXPECT_EQ(def.high.muscles.at("R_Zygomatic_Major"), 1.0);
    EXPECT_EQ(def.low.jaw_degrees, 0.0);
    EXPECT_EQ(def.high.jaw_degrees, 2.0);
    // the same as the shipped TOML definition
    Diagnostics d2;
    const auto db = *load_database(std::filesystem::path(YUZ_SOURCE_DIR) / "data/database", d2);
    const auto shipped = db.expression(Expression::Happiness);
    for (int level = 1; level <= 10; ++level) {
        const Pose a = pose_at_level(def, level), b = pose_at_level(shipped, level);
        EXPECT_DOUBLE_EQ(a.jaw_degrees, b.jaw_degrees);
        EXPECT_DOUBLE_EQ(a.muscles.at("L_Zygomatic_Major"), b.muscles.at("L_Zygomatic_Major"));
    }
}

TEST(ThesisFormat, NumbersBeforeANameAndWrongCounts) {
    Diagnostics d;
    read_thesis_expressions("0.5 1.0\nFEAR 1 2 3\n", "e.dat", muscles(), d);
    ASSERT_EQ(d.error_count(), 3u);
    EXPECT_EQ(d.items()[0].str(),
              "e.dat:1:1: error: expected the name of an expression before its numbers");
    EXPECT_EQ(d.items()[2].loc.line, 2);
}

}  // namespace yuz
