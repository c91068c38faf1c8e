#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <fstream>

namespace yuz {

namespace {

const std::filesystem::path kSource(YUZ_SOURCE_DIR);

std::vector<std::string> errors_of(std::string_view text) {
    Diagnostics d;
    parse_scene(text, "scenes/t.toml", d);
    std::vector<std::string> out;
    for (const auto& i : d.items()) out.push_back(i.str());
    return out;
}

std::string only_error(std::string_view text) {
    const auto e = errors_of(text);
    EXPECT_EQ(e.size(), 1u) << (e.empty() ? "" : e[0]) << (e.size() > 1 ? "\n" + e[1] : "");
    return e.empty() ? "" : e[0];
}

}  // namespace

TEST(SceneLoader, MerhabaLoads) {
    Diagnostics d;
    auto s = load_scene_or_script(kSource / "scenes/merhaba.toml", std::nullopt, d);
    ASSERT_TRUE(s) << (d.items().empty() ? "" : d.items()[0].str());
    EXPECT_TRUE(d.items().empty());
    EXPECT_EQ(s->script.encoding, ScriptEncoding::Utf8);
    EXPECT_NE(s->script.text.find("\\b{HAPPINESS 3}merhaba nasılsın?"), std::string::npos);
    EXPECT_EQ(s->script.origin.line, 11);  // the line after text = '''
    EXPECT_EQ(s->script.origin.column, 1);
    EXPECT_EQ(s->head, (kSource / "data/heads/default").lexically_normal());
    EXPECT_EQ(s->animation.fps, 25);
    EXPECT_EQ(s->animation.interpolation, Interpolation::Cosine);
    EXPECT_EQ(s->camera.focal_length_mm, 85);
    ASSERT_EQ(s->lights.size(), 4u);
    EXPECT_EQ(s->lights[0].type, LightType::Rect);
    EXPECT_EQ(s->lights[0].name, "key");
    EXPECT_EQ(s->lights[2].name, "lens_fill");
    EXPECT_EQ(s->lights[3].type, LightType::Environment);
    EXPECT_EQ(s->output.directory, (kSource / "renders/merhaba").lexically_normal());
    EXPECT_EQ(s->output.pattern, "merhaba.####.exr");
}

TEST(SceneLoader, DefaultsForEverythingButTheScript) {
    Diagnostics d;
    auto s = parse_scene("[script]\ntext = 'merhaba'\n", "/tmp/x/a.toml", d);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->animation.letter_duration, 0.12);
    EXPECT_EQ(s->render.width, 640);
    EXPECT_EQ(s->output.directory, std::filesystem::path("/tmp/x/renders"));
    EXPECT_EQ(s->script.origin.line, 2);
    EXPECT_EQ(s->script.origin.column, 9);  // after the opening quote
}

TEST(SceneLoader, PathsAreRelativeToTheSceneFile) {
    Diagnostics d;
    auto s = parse_scene("head = 'heads/h'\n[script]\ntext = 'a'\n[color]\nconfig = '../c.ocio'\n",
                         "/a/b/s.toml", d);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->head, std::filesystem::path("/a/b/heads/h"));
    EXPECT_EQ(s->color.config, std::filesystem::path("/a/c.ocio"));
}

TEST(SceneLoader, ScriptFileIsReadRelativeToTheScene) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "scene-file";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "say.txt") << "\\b{SMILE 2}selam";
    std::ofstream(dir / "s.toml") << "[script]\nfile = 'say.txt'\nencoding = 'ascii'\n";
    Diagnostics d;
    auto s = load_scene_or_script(dir / "s.toml", std::nullopt, d);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->script.text, "\\b{SMILE 2}selam");
    EXPECT_EQ(s->script.encoding, ScriptEncoding::Ascii);
    EXPECT_EQ(s->script.origin.file, (dir / "say.txt").string());
}

TEST(SceneLoader, BareScriptUsesDefaults) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "scene-bare";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "s.txt") << "merhaba";
    Diagnostics d;
    auto s = load_scene_or_script(dir / "s.txt", ScriptEncoding::Ascii, d);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->script.text, "merhaba");
    EXPECT_EQ(s->script.encoding, ScriptEncoding::Ascii);
    EXPECT_EQ(s->head.filename(), "default");
    EXPECT_EQ(s->animation.fps, 25);
    EXPECT_THROW(load_scene_or_script(dir / "s.obj", std::nullopt, d), UsageError);
}

TEST(SceneLoader, MissingFileIsAnError) {
    Diagnostics d;
    EXPECT_FALSE(load_scene_or_script("/nonexistent/x.toml", std::nullopt, d));
    ASSERT_EQ(d.error_count(), 1u);
    EXPECT_EQ(d.items()[0].str(), "/nonexistent/x.toml: error: cannot read the file");
    EXPECT_THROW(load_scene("/nonexistent/x.toml"), InputError);
}

TEST(SceneLoader, StrictErrorsWithPositions) {
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[animation]\nfsp = 25\n"),
              "scenes/t.toml:4:1: error: unknown key 'fsp' in [animation] (known keys: fps, "
              "letter_duration, pause_duration, punctuation_pause_duration, lead_in, lead_out, "
              "interpolation, pause, coarticulation, timing, timing_file, audio, voice, "
              "picture_lead_ms, blink_close_duration, blink_open_duration, auto)");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[animation]\nfps = '25'\n"),
              "scenes/t.toml:4:7: error: 'fps' must be an integer, not string");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[animation]\nfps = 11\n"),
              "scenes/t.toml:4:7: error: fps 11 does not divide a second into whole ticks (use "
              "e.g. 24, 25, 30, 48, 50, 60 or 120)");
    EXPECT_EQ(only_error("[animation]\nfps = 25\n"),
              "scenes/t.toml:1:1: error: the scene needs the key 'script'");
    EXPECT_EQ(only_error("[script]\nencoding = 'ascii'\n"),
              "scenes/t.toml:1:1: error: [script] needs 'text' (the script itself) or 'file' (a "
              "script file)");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[animation]\ninterpolation = 'cubic'\n"),
              "scenes/t.toml:4:17: error: 'interpolation' is \"cubic\"; it must be one of "
              "\"cosine\", \"sine\", \"linear\"");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[render]\nwidth = 0\n"),
              "scenes/t.toml:4:9: error: 'width' is 0; it must be from 1 to 16384");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[camera]\nposition = [0, 0]\n"),
              "scenes/t.toml:4:12: error: 'position' must be an array of three numbers [x, y, z]");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[camera]\nlook_at = [0, 0, 600]\n"),
              "scenes/t.toml:3:1: error: [camera] 'position' and 'look_at' are the same point");
    EXPECT_EQ(only_error("[script]\ntext = \"\\b{SMILE 3}a\"\n"),
              "scenes/t.toml:2:8: error: in a \"...\" string TOML reads \\b as a backspace: write "
              "the script in a literal string, '...' or '''...'''");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\nfile = 'b.txt'\n"),
              "scenes/t.toml:1:1: error: [script] has both 'text' and 'file': give one");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[output]\npattern = 'frame.exr'\n"),
              "scenes/t.toml:4:11: error: 'pattern' needs #### where the frame number goes");
}

TEST(SceneLoader, LightKeysDependOnTheType) {
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[[light]]\ntype = 'distant'\nradius = 3\n"
                         "direction = [0, 0, -1]\n"),
              "scenes/t.toml:5:1: error: unknown key 'radius' in [[light]] (a distant light takes: "
              "type, name, color, intensity, direction, angle_degrees)");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[[light]]\ntype = 'sphere'\nposition = [0,0,0]\n"),
              "scenes/t.toml:3:1: error: [[light]] needs the key 'radius'");
    EXPECT_EQ(only_error("[script]\ntext = 'a'\n[[light]]\nintensity = 2\n"),
              "scenes/t.toml:3:1: error: [[light]] needs the key 'type'");
}

TEST(SceneLoader, ReportsEveryProblem) {
    const auto e = errors_of(
        "[script]\ntext = 'a'\nbogus = 1\n[render]\nspp = -1\nfilter = 3\n"
        "[output]\nmovie = 'yes'\n[colour]\n");
    EXPECT_EQ(e.size(), 5u);
}

TEST(SceneLoader, TomlSyntaxErrorHasAPosition) {
    const auto e = only_error("[script]\ntext = 'a\n");
    EXPECT_EQ(e.substr(0, 16), "scenes/t.toml:2:");
}

}  // namespace yuz
