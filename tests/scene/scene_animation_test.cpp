#include "scene/scene_animation.h"

#include <gtest/gtest.h>

#include "scene/scene_loader.h"

namespace yuz {

TEST(SceneAnimation, MerhabaTimeline) {
    const SceneDesc scene =
        load_scene(std::filesystem::path(YUZ_SOURCE_DIR) / "scenes/merhaba.toml");
    const SceneAnimation anim = animate_scene(scene);
    std::string spoken;
    for (const auto& k : anim.timeline.letter_keys()) spoken += letter_utf8(k.letter);
    EXPECT_EQ(spoken, "merhabanasılsınyeniarabannasıl");
    EXPECT_EQ(anim.timeline.fps(), 25);
    EXPECT_EQ(anim.timeline.timing_source(), "fixed");
    // the first letter's keyframe is where the scene's lead-in ends
    EXPECT_EQ(anim.timeline.letter_keys()[0].time, ticks_from_seconds(scene.animation.lead_in));
    // the script's letters are located in the scene file: 'm' is on line 12 after the tag
    EXPECT_EQ(anim.timeline.letter_keys()[0].loc.line, 12);
    EXPECT_EQ(anim.timeline.letter_keys()[0].loc.column, 16);
}

TEST(SceneAnimation, CollectsScriptAndSettingsErrors) {
    Diagnostics d;
    auto scene = parse_scene("[script]\ntext = '\\b{HAPPINESS 12}a}'\n", "t.toml", d);
    ASSERT_TRUE(scene);
    EXPECT_FALSE(animate_scene(*scene, d));
    ASSERT_EQ(d.error_count(), 2u);
    EXPECT_EQ(d.items()[0].str(),
              "t.toml:2:22: error: HAPPINESS level 12 is out of range: levels are whole numbers "
              "from 1 to 10");
    EXPECT_EQ(d.items()[1].str(),
              "t.toml:2:26: error: stray '}' outside a tag (a tag is \\b{...} or \\e{...})");
    EXPECT_THROW(animate_scene(*scene), InputError);
}

}  // namespace yuz
