#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "image/exr_frame.h"
#include "image/frame_output.h"
#include "image/frame_paths.h"
#include "test_frames.h"

namespace yuz {

namespace fs = std::filesystem;

namespace {

std::vector<float> read_rgba(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    std::vector<float> px(in->spec().image_pixels() * 4);
    EXPECT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeFloat, px.data()));
    return px;
}

}  // namespace

TEST(FrameOutput, SceneLinearAlwaysGradedAndPreviewOnRequest) {
    const auto dir = test::output_dir("frame_output");
    ColorDesc color_desc;
    color_desc.cdl = CdlDesc{};
    color_desc.cdl->slope = {1.1, 1.0, 0.9};
    const ColorPipeline color(color_desc);
    FrameOutputSettings settings;
    settings.output.directory = dir;
    settings.output.pixel_type = ExrPixelType::Float;
    settings.output.png_previews = true;
    settings.graded_exr = true;
    settings.scene_hash = "feed";
    settings.version = "test";
    const auto frame = test::make_frame(6, 4, 12);
    const auto written = write_frame_outputs(frame, settings, color);

    EXPECT_EQ(written.exr, dir / "frame.0012.exr");
    ASSERT_TRUE(written.graded_exr && written.preview);
    EXPECT_TRUE(fs::exists(*written.preview));
    const auto ungraded = read_rgba(written.exr);
    const auto graded = read_rgba(*written.graded_exr);
    EXPECT_EQ(ungraded, frame.beauty);  // the scene-linear file is never graded
    ASSERT_EQ(graded.size(), ungraded.size());
    EXPECT_NE(graded[4 * 5], ungraded[4 * 5]);
    EXPECT_EQ(graded[4 * 5 + 3], ungraded[4 * 5 + 3]);  // alpha untouched

    auto in = OIIO::ImageInput::open(written.graded_exr->string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_int_attribute("yuz:graded"), 1);
    const auto expected = expected_frame(frame, 12, "feed");
    EXPECT_TRUE(is_complete_frame(written.exr, expected));
    EXPECT_TRUE(is_complete_frame(*written.graded_exr, expected));

    auto png = OIIO::ImageInput::open(written.preview->string());
    ASSERT_TRUE(png);
    EXPECT_EQ(png->spec().width, 6);
    EXPECT_EQ(png->spec().nchannels, 3);
    EXPECT_EQ(png->spec().format, OIIO::TypeUInt8);
}

TEST(FrameOutput, SettingsComeFromTheScene) {
    SceneDesc scene;
    scene.animation.fps = 30;
    scene.color.graded_exr = true;
    scene.output.pattern = "take.###.exr";
    const auto settings = frame_output_settings(scene, "hash", "1.2.3");
    EXPECT_EQ(settings.fps, 30);
    EXPECT_TRUE(settings.graded_exr);
    EXPECT_EQ(settings.output.pattern, "take.###.exr");
    EXPECT_EQ(settings.scene_hash, "hash");
    EXPECT_EQ(settings.version, "1.2.3");
}

}  // namespace yuz

namespace yuz {

TEST(FrameOutput, WritesOnlyTheLayersTheSceneAsksFor) {
    auto frame = test::make_frame();
    OutputDesc out;
    out.aovs = {"Z", "diffuse"};
    out.cryptomatte = false;
    keep_requested_layers(frame, out);
    std::vector<std::string> names;
    for (const auto& l : frame.aovs) names.push_back(l.name);
    EXPECT_EQ(names, (std::vector<std::string>{"Z", "diffuse_skin"}));
    EXPECT_TRUE(frame.cryptomattes.empty());
    const auto channels = exr_channel_names(frame);
    EXPECT_EQ(std::count(channels.begin(), channels.end(), "albedo.R"), 0);
    EXPECT_EQ(std::count(channels.begin(), channels.end(), "Z"), 1);

    auto all = test::make_frame();
    const auto before = all.aovs.size();
    keep_requested_layers(all, OutputDesc{});  // the default keeps every layer
    EXPECT_EQ(all.aovs.size(), before);
    EXPECT_FALSE(all.cryptomattes.empty());
}

}  // namespace yuz
