// The `yuz` command line as a user meets it: help, exit codes, timeline output and check.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "cli/run_yuz.h"

namespace yuz {

using test::run_yuz;

namespace {
const std::filesystem::path kSource(YUZ_SOURCE_DIR);
const std::string kMerhaba = (kSource / "scenes/merhaba.toml").string();

std::filesystem::path write_script(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "cli-scripts";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / name, std::ios::trunc) << text;
    return dir / name;
}
}  // namespace

TEST(Cli, HelpExitsZero) {
    for (const char* args : {"--help", "timeline --help", "check --help"}) {
        const auto r = run_yuz(args);
        EXPECT_EQ(r.exit_code, 0) << args;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << args;
    }
    EXPECT_NE(run_yuz("timeline --help").out.find("--ascii"), std::string::npos);
}

TEST(Cli, BadUsageExitsTwo) {
    EXPECT_EQ(run_yuz("").exit_code, 2);  // a subcommand is required
    EXPECT_EQ(run_yuz("frobnicate").exit_code, 2);
    EXPECT_EQ(run_yuz("timeline").exit_code, 2);  // no input
    EXPECT_EQ(run_yuz("timeline " + kMerhaba + " --jsn").exit_code, 2);
    const auto r = run_yuz("timeline scene.obj");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("expected a scene (.toml) or a script (.txt)"), std::string::npos);
}

TEST(Cli, BadInputExitsOne) {
    const auto missing = run_yuz("timeline /nonexistent/x.toml");
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_EQ(missing.err, "/nonexistent/x.toml: error: cannot read the file\n");
    const auto bad = write_script("bad.txt", "merhaba \\b{HAPPINESS 11}");
    const auto r = run_yuz("timeline " + bad.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(bad.string() + ":1:22: error: HAPPINESS level 11"), std::string::npos);
}

TEST(Cli, TimelineTableOfTheDefaultScene) {
    const auto r = run_yuz("timeline " + kMerhaba);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("frames at 25 fps"), std::string::npos);
    EXPECT_NE(r.out.find("HAPPINESS 3"), std::string::npos);
    EXPECT_NE(r.out.find("EYEBROW 8"), std::string::npos);
    EXPECT_NE(r.out.find(" m *"), std::string::npos);  // the first keyframe
}

TEST(Cli, TimelineJsonOfTheDefaultScene) {
    const auto r = run_yuz("timeline --json " + kMerhaba);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["fps"], 25);
    EXPECT_EQ(j["timing_source"], "fixed");
    const auto& keys = j["keyframes"];
    ASSERT_EQ(keys.size(), 30u);
    EXPECT_EQ(keys[0]["letter"], "m");
    EXPECT_DOUBLE_EQ(keys[0]["time"].get<double>(), 0.2);
    EXPECT_EQ(keys[10]["letter"], "ı");
    const auto& frames = j["frames"];
    ASSERT_GT(frames.size(), 100u);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const auto& f = frames[k];
        ASSERT_EQ(f["frame"], k + 1);  // clip frames are numbered from 1, as rendered
        EXPECT_NEAR(f["time"].get<double>(), k / 25.0, 1e-9);
        for (const char* key :
             {"letter", "keyframe", "expressions", "overlays", "blink", "jaw", "muscles"})
            ASSERT_TRUE(f.contains(key)) << key;
        EXPECT_EQ(f["muscles"].size(), 44u);
    }
    const auto& m_frame = frames[5];  // 0.2 s: the keyframe of 'm'
    EXPECT_TRUE(m_frame["keyframe"]);
    EXPECT_EQ(m_frame["letter"], "m");
    EXPECT_EQ(m_frame["expressions"]["HAPPINESS"], 3);
    EXPECT_NEAR(m_frame["muscles"]["L_Zygomatic_Major"].get<double>(), 0.65, 1e-6);
    EXPECT_NEAR(frames[3]["blink"]["left"].get<double>(), 1.0, 1e-6);  // the first blink closed
    // somewhere in the second sentence the eyebrows are up
    bool eyebrow = false;
    for (const auto& f : frames) eyebrow |= f["overlays"]["EYEBROW"] == 8;
    EXPECT_TRUE(eyebrow);
    // a pause frame has no letter
    bool pause = false;
    for (const auto& f : frames) pause |= f["letter"].is_null() && f["frame"] > 1;
    EXPECT_TRUE(pause);
}

// The spoken demo scene: letter times from espeak-ng, each with its time in the audio, and
// reading the timeline writes nothing (the WAV is a render's output).
TEST(Cli, TimelineJsonOfTheSpokenSceneWritesNothing) {
    std::ifstream in(kSource / "scenes/merhaba-speech.toml");
    std::string toml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "cli-spoken";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto replace = [&](const std::string& from, const std::string& to) {
        const auto at = toml.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        toml.replace(at, from.size(), to);
    };
    replace("\"../data/heads/default\"", "'" + (kSource / "data/heads/default").string() + "'");
    replace("\"../renders/merhaba-speech\"", "\"out\"");
    std::ofstream(dir / "spoken.toml") << toml;

    const auto r = run_yuz("timeline --json " + (dir / "spoken.toml").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["timing_source"].get<std::string>().rfind("espeak", 0), 0u) << j["timing_source"];
    const auto& keys = j["keyframes"];
    ASSERT_EQ(keys.size(), 30u);
    double last = -1;
    for (const auto& k : keys) {
        ASSERT_TRUE(k.contains("audio_start")) << k;
        const double heard = k["audio_start"].get<double>();
        EXPECT_GT(heard, last);
        last = heard;
        // the mouth leads the sound by the scene's 40 ms (a letter heard at once cannot lead)
        EXPECT_NEAR(heard - k["time"].get<double>(), std::min(heard, 0.040), 1e-6) << k;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "yuz timeline wrote into the output";
}

TEST(Cli, BareScriptAndAsciiFlag) {
    const auto s = write_script("ascii.txt", "\\b{SMILE 4}Seker gUzel");
    const auto utf8 = run_yuz("timeline --json " + s.string());
    ASSERT_EQ(utf8.exit_code, 0) << utf8.err;
    EXPECT_NE(utf8.err.find("warning"), std::string::npos);  // looks like the ASCII spelling
    const auto ascii = run_yuz("timeline --json --ascii " + s.string());
    ASSERT_EQ(ascii.exit_code, 0) << ascii.err;
    const auto j = nlohmann::json::parse(ascii.out);
    std::string spoken;
    for (const auto& k : j["keyframes"]) spoken += k["letter"].get<std::string>();
    EXPECT_EQ(spoken, "şekergüzel");
}

TEST(Cli, CheckListsEveryProblem) {
    const auto s = write_script("many.txt", "\\b{HAPPINESS 30}a\\b{FOO 1}b}\n\\e{SADNESS 1}c");
    const auto r = run_yuz("check " + s.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.out.find(":1:14: error: HAPPINESS level 30"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(":1:21: error: unknown tag 'FOO'"), std::string::npos);
    EXPECT_NE(r.out.find(":1:28: error: stray '}'"), std::string::npos);
    EXPECT_NE(r.out.find(":2:1: warning: \\e{SADNESS 1}: SADNESS is not on"), std::string::npos);
    EXPECT_NE(r.err.find("3 errors, 1 warning"), std::string::npos) << r.err;
}

TEST(Cli, CheckOfTheDefaultScene) {
    const auto r = run_yuz("check " + kMerhaba);
    if (std::filesystem::exists(kSource / "data/heads/default/head.toml")) {
        EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
        EXPECT_EQ(r.out.find("error"), std::string::npos) << r.out;
    } else {
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_NE(r.out.find("head.toml"), std::string::npos);
    }
}

TEST(Cli, WarningsDoNotFail) {
    const auto s = write_script("warn.txt", "\\b{ANGER 8}a\\b{ANGER 5}b");
    const auto r = run_yuz("check " + s.string());
    EXPECT_NE(r.out.find("warning: ANGER is at 8; raising it by 5 gives 13, clamped to 10"),
              std::string::npos);
    if (std::filesystem::exists(kSource / "data/heads/default/head.toml"))
        EXPECT_EQ(r.exit_code, 0);
}

}  // namespace yuz
