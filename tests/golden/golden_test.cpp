// Golden images: small scenes rendered at low resolution and few samples, compared with the
// references in tests/golden/ref/ under the tolerance policy of image_compare.h. Together they
// cover the face (neutral, expressions, a letter of each visual class, open jaw, blink, gaze,
// pupil and iris), motion blur, depth of field, each light type, material overrides, the
// display transform and a CDL grade, and the AOV and Cryptomatte channels.
// `YUZ_UPDATE_GOLDEN=1 ctest -R golden` rewrites the references (README: when that is right).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "golden/golden_render.h"

namespace yuz::golden {

// Test names and messages show the case's name, not its bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) {
    *os << c.name;
}

namespace {

namespace fs = std::filesystem;

GoldenCase golden(const std::string& name, std::vector<int> frames, bool all = false) {
    return {name, golden_dir() / "scenes" / (name + ".toml"), std::move(frames), all};
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesReference) {
    const std::string failures = check_case(GetParam());
    EXPECT_EQ(failures, "") << failures;
}

// Clip frames are numbered from 1; each scene's comment says what its frames show.
// Named so that `ctest -R golden` selects them all (ctest's -R is case-sensitive).
INSTANTIATE_TEST_SUITE_P(
    golden, Golden,
    ::testing::Values(golden("neutral", {1}, true),  // also every AOV and Cryptomatte channel
                      golden("expressions", {2, 3, 4, 5, 6, 7}),
                      golden("letters", {2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14}),
                      golden("blink", {3, 5}), golden("gaze", {2}), golden("motion_blur", {3}),
                      golden("depth_of_field", {1}), golden("light_distant", {1}),
                      golden("light_environment", {1}), golden("materials", {2}),
                      golden("graded", {1})),
    [](const auto& info) { return info.param.name; });

// --- Each golden test can fail: a scene changed in one place no longer matches. ---

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void replace_once(std::string& text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "the scene no longer holds: " << from;
    text.replace(at, from.size(), to);
}

// A copy of a golden scene in the build tree, with its relative head path made absolute.
fs::path mutant_scene(const std::string& name, const std::string& from_scene, std::string text) {
    const fs::path dir = output_dir(name);
    fs::create_directories(dir);
    const std::string head = "head = \"../../../data/heads/default\"";
    const auto at = text.find(head);
    if (at != std::string::npos)
        text.replace(
            at, head.size(),
            "head = \"" + (fs::path(YUZ_SOURCE_DIR) / "data/heads/default").string() + "\"");
    const fs::path path = dir / (from_scene + ".toml");
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

TEST(golden_can_fail, UnchangedCopyOfASceneMatches) {
    // The control for the tests below: the same scene from another folder still matches.
    if (updating_references()) GTEST_SKIP() << "references are being rewritten";
    const auto scene = golden_dir() / "scenes/neutral.toml";
    const GoldenCase copy{
        "copy_neutral", mutant_scene("copy_neutral", "neutral", slurp(scene)), {1}, true};
    const std::string failures = check_against(copy, "neutral");
    EXPECT_EQ(failures, "") << failures;
}

TEST(golden_can_fail, OneMaterialColourChanged) {
    if (updating_references()) GTEST_SKIP() << "references are being rewritten";
    // The lips a little bluer than the head's own [0.52, 0.25, 0.23].
    std::string text = slurp(golden_dir() / "scenes/neutral.toml");
    text += "\n[[material]]\npart = \"lips\"\nalbedo = [0.52, 0.25, 0.33]\n";
    const GoldenCase c{
        "mutant_material", mutant_scene("mutant_material", "neutral", text), {1}, true};
    const std::string failures = check_against(c, "neutral");
    EXPECT_NE(failures.find("colour channels of neutral.0001.exr"), std::string::npos) << failures;
    // The PNG preview (the display transform of the same pixels) differs too.
    EXPECT_NE(failures.find("colour channels of neutral.0001.png"), std::string::npos) << failures;
    // A colour change moves no geometry: the data and ID channels still match.
    EXPECT_EQ(failures.find("normal (N)"), std::string::npos) << failures;
    EXPECT_EQ(failures.find("depth (Z)"), std::string::npos) << failures;
    EXPECT_EQ(failures.find("Cryptomatte"), std::string::npos) << failures;
    // The files a person needs are named and exist.
    const fs::path failed = output_dir("mutant_material") / "failed" / "neutral.0001.exr";
    EXPECT_TRUE(fs::exists(failed / "rendered.exr"));
    EXPECT_TRUE(fs::exists(failed / "reference.exr"));
    EXPECT_TRUE(fs::exists(failed / "difference-0.png"));
    EXPECT_NE(failures.find((failed / "difference-0.png").string()), std::string::npos);
}

TEST(golden_can_fail, OneMuscleValueChanged) {
    if (updating_references()) GTEST_SKIP() << "references are being rewritten";
    // A copy of the database where HAPPINESS at level 10 pulls one Zygomatic Major less.
    const fs::path db = output_dir("mutant_muscle") / "database";
    fs::remove_all(db);
    fs::create_directories(db);
    for (const auto& e : fs::directory_iterator(fs::path(YUZ_SOURCE_DIR) / "data/database"))
        fs::copy_file(e.path(), db / e.path().filename());
    std::string expressions = slurp(db / "expressions.toml");
    const auto high = expressions.find("[HAPPINESS.high]");
    ASSERT_NE(high, std::string::npos);
    const std::string muscle = "muscles.L_Zygomatic_Major = ";
    const auto at = expressions.find(muscle, high);
    ASSERT_NE(at, std::string::npos);
    const auto end = expressions.find('\n', at);
    expressions.replace(at, end - at, muscle + "0.7");
    std::ofstream(db / "expressions.toml", std::ios::binary) << expressions;

    std::string text = slurp(golden_dir() / "scenes/expressions.toml");
    text = "database = \"" + db.string() + "\"\n" + text;
    // Clip frame 6 is HAPPINESS 10.
    const GoldenCase c{"mutant_muscle", mutant_scene("mutant_muscle", "expressions", text), {6}};
    const std::string failures = check_against(c, "expressions");
    EXPECT_NE(failures.find("colour channels of expressions.0006.exr"), std::string::npos)
        << failures;
}

TEST(golden_can_fail, OneTagChanged) {
    if (updating_references()) GTEST_SKIP() << "references are being rewritten";
    // Gaze 25 degrees to the left instead of 30.
    std::string text = slurp(golden_dir() / "scenes/gaze.toml");
    replace_once(text, "\\b{EYEGAZE 30 15}", "\\b{EYEGAZE 25 15}");
    const GoldenCase c{"mutant_tag", mutant_scene("mutant_tag", "gaze", text), {2}};
    const std::string failures = check_against(c, "gaze");
    EXPECT_NE(failures.find("colour channels of gaze.0002.exr"), std::string::npos) << failures;
}

}  // namespace
}  // namespace yuz::golden
