#include "database/database.h"

#include <gtest/gtest.h>

#include <fstream>

namespace yuz {

namespace {

const std::filesystem::path kShipped = std::filesystem::path(YUZ_SOURCE_DIR) / "data/database";

double muscle(const Pose& p, const std::string& name) {
    auto it = p.muscles.find(name);
    return it == p.muscles.end() ? 0.0 : it->second;
}

// A copy of the shipped database with one file replaced.
std::filesystem::path database_with(const std::string& file, const std::string& text) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "database" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const char* f : {"muscles.toml", "letters.toml", "expressions.toml", "overlays.toml"})
        std::filesystem::copy_file(kShipped / f, dir / f);
    std::ofstream(dir / file, std::ios::trunc) << text;
    return dir;
}

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(Database, ShippedDataLoads) {
    Diagnostics d;
    auto db = load_database(kShipped, d);
    ASSERT_TRUE(db);
    EXPECT_TRUE(d.items().empty());
    ASSERT_EQ(db->muscles.size(), 44u);
    EXPECT_EQ(db->muscles[0], "L_Zygomatic_Major");
    EXPECT_EQ(db->muscles[34], "Orbicularis_Oris_Protrude");
    EXPECT_EQ(db->muscles[38], "R_Incisivus_Labii_Inferioris");
    EXPECT_EQ(db->muscles[40], "R_Orbicularis_Oculi");
    EXPECT_EQ(db->muscles[41], "Procerus");
    EXPECT_EQ(db->muscles[43], "R_Orbicularis_Oculi_Palpebral");
}

TEST(Database, ShippedPosturesArePlausibleForTheirMuscles) {
    Diagnostics d;
    auto db = *load_database(kShipped, d);
    const Pose& a = db.posture(VisualClass::A);
    EXPECT_EQ(a.jaw_degrees, 12.0);
    EXPECT_GT(muscle(a, "Orbicularis_Oris_Left"), 0);
    const Pose& b = db.posture(VisualClass::BMP);
    EXPECT_EQ(b.jaw_degrees, 0.0);
    // (lightly: on the default head more pinches the lips' middle into a bow tie)
    EXPECT_GT(muscle(b, "Orbicularis_Oris_Upper"), 0.1);
    EXPECT_GT(muscle(b, "Orbicularis_Oris_Lower"), 0.1);
    for (VisualClass c : {VisualClass::OO, VisualClass::UU}) {
        EXPECT_GT(muscle(db.posture(c), "Orbicularis_Oris_Protrude"), 0.3);
        EXPECT_GT(muscle(db.posture(c), "Orbicularis_Oris_Left"), 0.3);
    }
    EXPECT_GT(muscle(db.posture(VisualClass::EIY), "L_Risorius"), 0.3);
    EXPECT_GT(muscle(db.posture(VisualClass::FV), "L_Incisivus_Labii_Inferioris"), 0.3);
    // the mouth opens more for a than for the bilabials, the sibilants or u
    EXPECT_GT(a.jaw_degrees, db.posture(VisualClass::SSZ).jaw_degrees);
    EXPECT_GT(a.jaw_degrees, db.posture(VisualClass::UU).jaw_degrees);
}

TEST(Database, HappinessIsFigureA5) {
    Diagnostics d;
    auto db = *load_database(kShipped, d);
    const auto& h = db.expression(Expression::Happiness);
    EXPECT_EQ(muscle(h.low, "L_Zygomatic_Major"), 0.5);
    EXPECT_EQ(muscle(h.low, "R_Zygomatic_Major"), 0.5);
    EXPECT_EQ(muscle(h.high, "L_Zygomatic_Major"), 1.0);
    EXPECT_EQ(h.low.jaw_degrees, 0.0);
    EXPECT_EQ(h.high.jaw_degrees, 2.0);
    EXPECT_NEAR(muscle(pose_at_level(h, 3), "L_Zygomatic_Major"), 0.65, 1e-12);
    EXPECT_GT(muscle(db.overlay(LevelOverlay::Eyebrow).high, "L_Frontalis_Inner"), 0.5);
    EXPECT_GT(muscle(db.overlay(LevelOverlay::Smile).high, "R_Zygomatic_Major"), 0.5);
}

TEST(Database, UnknownMuscleIsAnErrorWithItsPlace) {
    auto text = read(kShipped / "letters.toml");
    text +=
        "\n[h.tongue]\nbase = [0, 0, 0]\nsections = [[1,0,0,0,0],[1,0,0,0,0],[1,0,0,0,0],"
        "[1,0,0,0,0]]\n";
    const auto dir = database_with("letters.toml", text);
    // a second file with a bad muscle name at a known place
    std::ofstream(dir / "overlays.toml", std::ios::trunc)
        << "[SMILE.low]\nmuscles.L_Zygomatic_Majr = 0.3\n[SMILE.high]\n[EYEBROW.low]\n"
           "[EYEBROW.high]\njaw_degrees = \"up\"\n";
    Diagnostics d;
    EXPECT_FALSE(load_database(dir, d));
    ASSERT_EQ(d.error_count(), 2u) << d.items()[0].str();
    EXPECT_EQ(d.items()[0].loc.line, 2);
    EXPECT_EQ(d.items()[0].loc.column, 9);
    EXPECT_EQ(d.items()[0].message,
              "unknown muscle 'L_Zygomatic_Majr' in SMILE.low (muscles.toml lists the head's "
              "muscles)");
    EXPECT_EQ(d.items()[1].loc.line, 6);
    EXPECT_EQ(d.items()[1].message, "'jaw_degrees' must be a number, not string");
}

TEST(Database, StrictAboutKeysAndClasses) {
    const auto dir = database_with("letters.toml", read(kShipped / "letters.toml") +
                                                       "\n[m]\njaw_degrees = 1.0\n"
                                                       "[\"ğ\"]\njaw_degrees = 1.0\n");
    std::ofstream(dir / "expressions.toml", std::ios::app) << "\n[JOY.low]\n[JOY.high]\n";
    Diagnostics d;
    EXPECT_FALSE(load_database(dir, d));
    ASSERT_EQ(d.error_count(), 3u);
    EXPECT_EQ(d.items()[0].message, "'m' is not a visual class: 'm' belongs to class 'b' (b m p)");
    EXPECT_EQ(d.items()[1].message,
              "'ğ' is not a visual class: ğ has no posture, it lengthens the vowel before it");
    EXPECT_EQ(d.items()[2].message.substr(0, 40), "unknown key 'JOY' in expressions.toml (e");
}

TEST(Database, MissingEntriesAreErrors) {
    const auto dir = database_with("expressions.toml", "[HAPPINESS.low]\n");
    Diagnostics d;
    EXPECT_FALSE(load_database(dir, d));
    // five expressions missing, and HAPPINESS has no high
    EXPECT_EQ(d.error_count(), 6u);
    EXPECT_EQ(d.items()[0].message, "expressions.toml needs the key 'SURPRISE'");
}

TEST(Database, SyntaxErrorHasAPosition) {
    const auto dir = database_with("muscles.toml", "muscles = [\"A\",\n  \"B\" \"C\"]\n");
    Diagnostics d;
    EXPECT_FALSE(load_database(dir, d));
    ASSERT_EQ(d.error_count(), 1u);
    EXPECT_EQ(d.items()[0].loc.line, 2);
    EXPECT_GT(d.items()[0].loc.column, 1);
}

TEST(Database, DuplicateMuscleIsAnError) {
    const auto dir = database_with("muscles.toml", "muscles = [\"A\", \"B\", \"A\"]\n");
    Diagnostics d;
    EXPECT_FALSE(load_database(dir, d));
    ASSERT_EQ(d.error_count(), 1u);
    EXPECT_EQ(d.items()[0].message, "muscle 'A' is listed twice");
    EXPECT_EQ(d.items()[0].loc.column, 22);
}

}  // namespace yuz
