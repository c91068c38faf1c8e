// `yuz pose` end to end: the OBJ's groups, and exit codes for bad input and bad usage.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "face/synthetic_head.h"

namespace yuz {
namespace {

const std::string kClassic = std::string(YUZ_SHARED_DIR) + "/reference/parke-waters-face";

int run(const std::string& args) {
    const int status =
        std::system((std::string(YUZ_EXECUTABLE) + " " + args + " 2>/dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::set<std::string> groups(const std::filesystem::path& obj) {
    std::ifstream in(obj);
    std::set<std::string> g;
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("g ", 0) == 0) g.insert(line.substr(2));
    return g;
}

TEST(PoseCommand, WritesEveryPartAsAGroup) {
    const auto dir = test::fresh_dir("cli");
    const auto head = test::write_synthetic_head(dir / "head");
    const auto out = dir / "posed.obj";
    // The head may follow repeatable options: each takes one value.
    ASSERT_EQ(run("pose --muscle L_Zygomatic_Major=0.7 " + head.string() +
                  " --muscle R_Frontalis=0.2 --jaw 8 --gaze 10,5 "
                  "--blink left --tongue-section 4=1.0,0.2,0.3,0.4,0.2 --refine 1 -o " +
                  out.string()),
              0);
    EXPECT_EQ(groups(out),
              (std::set<std::string>{"face", "teeth_upper", "teeth_lower", "tongue",
                                     "eye_left_eyeball", "eye_left_iris", "eye_left_pupil",
                                     "eye_right_eyeball", "eye_right_iris", "eye_right_pupil"}));
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("\nvn "), std::string::npos);
    EXPECT_NE(text.str().find("usemtl skin"), std::string::npos);
}

TEST(PoseCommand, PosesTheClassicFilesWithEitherFormula) {
    const auto dir = test::fresh_dir("cli_classic");
    for (const char* formula : {"waters1987", "parke-waters-1996"}) {
        const auto out = dir / (std::string(formula) + ".obj");
        ASSERT_EQ(run("pose --classic " + kClassic + " --formula " + formula +
                      " --muscle L_Zygomatic_Major=1 --tongue-base 0,-3,6 -o " + out.string()),
                  0);
        EXPECT_EQ(groups(out), (std::set<std::string>{"face", "tongue"}));
    }
}

// The face group's vertex lines.
std::vector<std::string> face_vertices(const std::filesystem::path& obj) {
    std::ifstream in(obj);
    std::vector<std::string> v;
    std::string line;
    bool in_face = false;
    while (std::getline(in, line)) {
        if (line.rfind("g ", 0) == 0) in_face = line == "g face";
        if (in_face && line.rfind("v ", 0) == 0) v.push_back(line);
    }
    return v;
}

TEST(PoseCommand, LettersAndExpressionsComeFromTheDatabase) {
    const auto dir = test::fresh_dir("cli_letter");
    const auto head = test::write_synthetic_head(dir / "head");
    const auto rest = dir / "rest.obj", a = dir / "a.obj", happy = dir / "happy.obj";
    ASSERT_EQ(run("pose " + head.string() + " -o " + rest.string()), 0);
    // The database names muscles the synthetic head lacks: refused, unless lenient.
    EXPECT_EQ(run("pose " + head.string() + " --letter a -o " + a.string()), 1);
    ASSERT_EQ(run("pose " + head.string() + " --letter a --lenient-muscles -o " + a.string()), 0);
    // Letter a opens the jaw, so the lower face moves.
    EXPECT_NE(face_vertices(a), face_vertices(rest));
    EXPECT_EQ(face_vertices(a).size(), face_vertices(rest).size());
    EXPECT_EQ(run("pose " + head.string() + " --letter q --lenient-muscles -o " + a.string()), 2);
    EXPECT_EQ(run("pose " + head.string() + " --expression JOY=3 -o " + happy.string()), 2);
    EXPECT_EQ(run("pose " + head.string() + " --expression HAPPINESS=11 -o " + happy.string()), 2);
    // On the shipped default head every database muscle exists: strict posing works.
    const std::filesystem::path def = std::filesystem::path(YUZ_SOURCE_DIR) / "data/heads/default";
    if (std::filesystem::exists(def / "head.toml")) {
        EXPECT_EQ(run("pose " + def.string() + " --letter a --expression HAPPINESS=5 -o " +
                      happy.string()),
                  0);
    }
}

TEST(PoseCommand, BadInputExitsOneAndBadUsageTwo) {
    const auto dir = test::fresh_dir("cli_bad");
    const auto head = test::write_synthetic_head(dir / "head");
    const auto out = (dir / "x.obj").string();
    EXPECT_EQ(run("pose " + head.string() + " --muscle No_Such=1 -o " + out), 1);
    EXPECT_EQ(run("pose " + (dir / "nowhere").string() + " -o " + out), 1);
    EXPECT_EQ(run("pose " + head.string() + " --gaze 10 -o " + out), 2);
    EXPECT_EQ(run("pose " + head.string() + " --blink up -o " + out), 2);
    EXPECT_EQ(run("pose " + head.string() + " --tongue-section 5=1,1,1,1,1 -o " + out), 2);
    EXPECT_EQ(run("pose --classic " + kClassic + " --formula hooke -o " + out), 2);
    EXPECT_EQ(run("pose " + head.string() + " --formula waters1987 -o " + out), 2);
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace yuz
