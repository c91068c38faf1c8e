#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <thread>
#include <vector>

#include "core/error.h"
#include "image/color_pipeline.h"
#include "image/preview.h"
#include "test_frames.h"

namespace yuz {

namespace {

// The tests use yuz's own config whatever the developer's shell has in $OCIO.
class WithoutStudioConfig : public ::testing::Environment {
    void SetUp() override { ::unsetenv("OCIO"); }
};
const auto* const without_studio_config =
    ::testing::AddGlobalTestEnvironment(new WithoutStudioConfig);

// The sRGB OETF (IEC 61966-2-1), written out independently of OpenColorIO.
double srgb_encode(double x) {
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
}

// ACEScct (S-2016-001) by hand.
double acescct_encode(double x) {
    return x <= 0.0078125 ? 10.5402377416545 * x + 0.0729055341958355
                          : (std::log2(x) + 9.72) / 17.52;
}
double acescct_decode(double y) {
    return y <= 0.155251141552511 ? (y - 0.0729055341958355) / 10.5402377416545
                                  : std::pow(2.0, y * 17.52 - 9.72);
}

// ASC CDL v1.2: clamp(in * slope + offset)^power, then saturation about Rec.709 luma, clamped.
std::array<double, 3> asc_cdl(std::array<double, 3> in, const CdlDesc& cdl) {
    std::array<double, 3> out;
    for (int c = 0; c < 3; ++c)
        out[c] = std::pow(std::clamp(in[c] * cdl.slope[c] + cdl.offset[c], 0.0, 1.0), cdl.power[c]);
    const double luma = 0.2126 * out[0] + 0.7152 * out[1] + 0.0722 * out[2];
    for (int c = 0; c < 3; ++c)
        out[c] = std::clamp(luma + cdl.saturation * (out[c] - luma), 0.0, 1.0);
    return out;
}

CdlDesc test_cdl() {
    CdlDesc cdl;
    cdl.slope = {1.2, 1.0, 0.8};
    cdl.offset = {0.01, 0.0, -0.02};
    cdl.power = {1.1, 1.0, 0.9};
    cdl.saturation = 0.8;
    return cdl;
}

std::array<float, 3> display_of(const ColorPipeline& p, std::array<float, 3> rgb) {
    const float rgba[4] = {rgb[0], rgb[1], rgb[2], 1};
    std::array<float, 3> out;
    p.to_display(rgba, 1, out.data());
    return out;
}

}  // namespace

TEST(ColorPipeline, UntonemappedViewIsTheSrgbCurveOfLinearRec709) {
    ColorDesc desc;
    desc.working_space = "Linear Rec.709 (sRGB)";
    desc.view = "Un-tone-mapped";
    const ColorPipeline p(desc);
    for (const std::array<float, 3> v :
         {std::array<float, 3>{0.18f, 0.5f, 0.002f}, std::array<float, 3>{1.0f, 0.02f, 0.75f}}) {
        const auto out = display_of(p, v);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], srgb_encode(v[c]), 2e-4) << c;
    }
    // What the PNG preview holds: the same values in 8 bits, rounded.
    FrameBuffer f;
    f.width = 1;
    f.height = 1;
    f.beauty = {0.18f, 0.5f, 0.002f, 1.0f};
    const auto bytes = display_pixels_8bit(f, p);
    EXPECT_EQ(bytes[0], static_cast<int>(std::lround(srgb_encode(0.18) * 255)));
    EXPECT_EQ(bytes[1], static_cast<int>(std::lround(srgb_encode(0.5) * 255)));
    EXPECT_EQ(bytes[2], static_cast<int>(std::lround(srgb_encode(0.002) * 255)));
}

TEST(ColorPipeline, DefaultViewIsTheAcesToneScaleWhichRollsOffHighlights) {
    const ColorPipeline aces{ColorDesc{}};
    EXPECT_EQ(aces.working_space(), "ACEScg");
    EXPECT_EQ(aces.view(), "ACES 1.0 - SDR Video");
    ColorDesc plain_desc;
    plain_desc.view = "Un-tone-mapped";
    const ColorPipeline plain(plain_desc);
    // Four times diffuse white still shows detail under the tone scale; it clips without.
    EXPECT_LT(display_of(aces, {4, 4, 4})[1], 0.99f);
    EXPECT_FLOAT_EQ(display_of(plain, {4, 4, 4})[1], 1.0f);
    EXPECT_LT(display_of(aces, {4, 4, 4})[1], display_of(aces, {8, 8, 8})[1]);
    // Grey stays grey.
    const auto grey = display_of(aces, {0.18f, 0.18f, 0.18f});
    EXPECT_NEAR(grey[0], grey[1], 1e-4);
    EXPECT_NEAR(grey[2], grey[1], 1e-4);
}

TEST(ColorPipeline, CdlIsTheAscFormulaInAcescct) {
    ColorDesc desc;
    desc.cdl = test_cdl();
    const ColorPipeline p(desc);
    EXPECT_TRUE(p.has_grade());
    for (const std::array<double, 3> in :
         {std::array<double, 3>{0.18, 0.05, 0.9}, std::array<double, 3>{2.5, 0.004, 0.3}}) {
        // ACEScg and ACEScct share AP1 primaries: only the curve lies between them.
        std::array<double, 3> log;
        for (int c = 0; c < 3; ++c) log[c] = acescct_encode(in[c]);
        const auto graded = asc_cdl(log, *desc.cdl);
        float rgba[4] = {float(in[0]), float(in[1]), float(in[2]), 1};
        p.grade_scene_linear(rgba, 1);
        for (int c = 0; c < 3; ++c) {
            const double want = acescct_decode(graded[c]);
            EXPECT_NEAR(rgba[c], want, 2e-4 * std::max(1.0, want)) << c;
        }
        EXPECT_EQ(rgba[3], 1.0f);
    }
}

TEST(ColorPipeline, CdlInALinearGradingSpaceIsTheFormulaItself) {
    ColorDesc desc;
    desc.cdl = test_cdl();
    desc.grading_space = "ACEScg";
    const ColorPipeline p(desc);
    const std::array<double, 3> in{0.4, 0.25, 0.7};
    const auto want = asc_cdl(in, *desc.cdl);
    float rgba[4] = {0.4f, 0.25f, 0.7f, 1};
    p.grade_scene_linear(rgba, 1);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgba[c], want[c], 1e-4) << c;
}

TEST(ColorPipeline, CdlFromACcFileEqualsTheSameNumbers) {
    const auto dir = test::output_dir("cdl_file");
    const auto file = dir / "shot.cc";
    std::ofstream(file) << R"(<ColorCorrection id="shot010">
  <SOPNode><Slope>1.2 1.0 0.8</Slope><Offset>0.01 0.0 -0.02</Offset><Power>1.1 1.0 0.9</Power></SOPNode>
  <SatNode><Saturation>0.8</Saturation></SatNode>
</ColorCorrection>
)";
    ColorDesc by_numbers, by_file;
    by_numbers.cdl = test_cdl();
    by_file.cdl = CdlDesc{};
    by_file.cdl->file = file;
    const ColorPipeline a(by_numbers), b(by_file);
    float x[4] = {0.3f, 0.6f, 0.1f, 1}, y[4] = {0.3f, 0.6f, 0.1f, 1};
    a.grade_scene_linear(x, 1);
    b.grade_scene_linear(y, 1);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], y[c], 1e-6);
    EXPECT_GT(std::abs(x[0] - 0.3f), 0.01f);  // the grade did something

    by_file.cdl->file = dir / "missing.cc";
    EXPECT_THROW(ColorPipeline{by_file}, InputError);
}

TEST(ColorPipeline, GradesPremultipliedColourAsIfUnpremultiplied) {
    ColorDesc desc;
    desc.cdl = test_cdl();
    const ColorPipeline p(desc);
    float opaque[4] = {0.2f, 0.4f, 0.6f, 1}, half[4] = {0.1f, 0.2f, 0.3f, 0.5f};
    p.grade_scene_linear(opaque, 1);
    p.grade_scene_linear(half, 1);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(half[c], 0.5f * opaque[c], 1e-6);
    EXPECT_EQ(half[3], 0.5f);
}

TEST(ColorPipeline, PrimaryExposureOfOneStopDoublesSceneLinear) {
    ColorDesc desc;
    desc.primary = PrimaryGradeDesc{};
    desc.primary->exposure = 1;
    const ColorPipeline p(desc);
    float rgba[4] = {0.1f, 0.3f, 1.5f, 1};
    p.grade_scene_linear(rgba, 1);
    EXPECT_NEAR(rgba[0], 0.2f, 1e-5);
    EXPECT_NEAR(rgba[1], 0.6f, 1e-5);
    EXPECT_NEAR(rgba[2], 3.0f, 1e-4);
}

TEST(ColorPipeline, WarmLookWarmsThePreviewOnly) {
    ColorDesc plain_desc, warm_desc;
    warm_desc.look = "Warm";
    const ColorPipeline plain(plain_desc), warm(warm_desc);
    EXPECT_FALSE(plain.has_grade());
    const auto a = display_of(plain, {0.2f, 0.2f, 0.2f});
    const auto b = display_of(warm, {0.2f, 0.2f, 0.2f});
    EXPECT_GT(b[0] - b[2], a[0] - a[2] + 0.01f);  // redder relative to blue
}

TEST(ColorPipeline, OnePipelineServesManyThreadsWithTheSameResult) {
    ColorDesc desc;
    desc.look = "Warm";
    desc.cdl = test_cdl();
    desc.primary = PrimaryGradeDesc{};
    desc.primary->contrast = 1.2;
    const ColorPipeline p(desc);
    std::vector<float> rgba;
    for (int i = 0; i < 4096; ++i) rgba.insert(rgba.end(), {i / 512.0f, 0.3f, 1.0f / (1 + i), 1});
    std::vector<float> alone(4096 * 3);
    p.to_display(rgba.data(), 4096, alone.data());
    std::vector<std::vector<float>> results(4, std::vector<float>(4096 * 3));
    std::vector<std::thread> threads;
    for (auto& r : results)
        threads.emplace_back([&p, &rgba, &r] {
            for (int repeat = 0; repeat < 20; ++repeat) p.to_display(rgba.data(), 4096, r.data());
        });
    for (auto& t : threads) t.join();
    for (const auto& r : results) EXPECT_EQ(r, alone);
}

TEST(ColorPipeline, ChromaticitiesComeFromTheTransformNotTheName) {
    ColorDesc desc;
    const ColorPipeline acescg(desc);
    ASSERT_TRUE(acescg.working_chromaticities());
    EXPECT_FLOAT_EQ((*acescg.working_chromaticities())[0], 0.713f);    // AP1 red x
    EXPECT_FLOAT_EQ((*acescg.working_chromaticities())[6], 0.32168f);  // ACES white x
    desc.working_space = "lin_rec709";                                 // an alias
    const ColorPipeline rec709(desc);
    EXPECT_EQ(rec709.working_space(), "Linear Rec.709 (sRGB)");
    ASSERT_TRUE(rec709.working_chromaticities());
    EXPECT_FLOAT_EQ((*rec709.working_chromaticities())[0], 0.64f);
    EXPECT_FLOAT_EQ((*rec709.working_chromaticities())[7], 0.3290f);
    desc.working_space = "Raw";
    EXPECT_FALSE(ColorPipeline(desc).working_chromaticities());
}

TEST(ColorPipeline, StudioConfigFromTheSceneWithItsOwnNames) {
    const auto dir = test::output_dir("studio_config");
    const auto config = dir / "studio.ocio";
    std::ofstream(config) << R"(ocio_profile_version: 2.1
roles:
  aces_interchange: aces
  default: aces
  scene_linear: lin_ap1
  data: raw
displays:
  Monitor:
    - !<View> {name: Plain, colorspace: monitor_srgb}
colorspaces:
  - !<ColorSpace> {name: aces}
  - !<ColorSpace>
    name: lin_ap1
    to_scene_reference: !<BuiltinTransform> {style: ACEScg_to_ACES2065-1}
  - !<ColorSpace>
    name: monitor_srgb
    from_scene_reference: !<GroupTransform>
      children:
        - !<BuiltinTransform> {style: UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD}
        - !<BuiltinTransform> {style: DISPLAY - CIE-XYZ-D65_to_sRGB}
  - !<ColorSpace> {name: raw, isdata: true}
)";
    ::unsetenv("OCIO");
    ColorDesc desc;
    desc.config = config;
    desc.working_space = "scene_linear";  // a role
    desc.display = "Monitor";
    const ColorPipeline p(desc);
    EXPECT_EQ(p.config_path(), config);
    EXPECT_EQ(p.working_space(), "lin_ap1");
    EXPECT_EQ(p.view(), "Plain");
    ASSERT_TRUE(p.working_chromaticities());
    EXPECT_FLOAT_EQ((*p.working_chromaticities())[2], 0.165f);  // AP1 green x
    // No color_timing role: a CDL grades in the working space itself.
    desc.cdl = test_cdl();
    const ColorPipeline graded(desc);
    float rgba[4] = {0.4f, 0.25f, 0.7f, 1};
    graded.grade_scene_linear(rgba, 1);
    const auto want = asc_cdl({0.4, 0.25, 0.7}, *desc.cdl);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgba[c], want[c], 1e-4) << c;
}

TEST(ColorPipeline, UnknownNamesListWhatTheConfigHas) {
    ColorDesc desc;
    desc.working_space = "ACEScgg";
    try {
        ColorPipeline p(desc);
        FAIL() << "accepted an unknown colour space";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("color.working_space"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("'ACEScg'"), std::string::npos);
    }
    desc = ColorDesc{};
    desc.view = "Filmic";
    EXPECT_THROW(ColorPipeline{desc}, InputError);
    desc = ColorDesc{};
    desc.look = "Teal";
    EXPECT_THROW(ColorPipeline{desc}, InputError);
}

TEST(ColorPipeline, OcioEnvironmentVariableWinsOverTheScene) {
    const auto dir = test::output_dir("ocio_env");
    ColorDesc desc;
    desc.config = dir / "scene.ocio";  // does not exist: must not even be looked at
    ::setenv("OCIO", (dir / "studio.ocio").c_str(), 1);
    EXPECT_EQ(resolve_color_config(desc.config), dir / "studio.ocio");
    try {
        ColorPipeline p(desc);
        FAIL() << "a missing $OCIO config was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("studio.ocio"), std::string::npos);
    }
    ::unsetenv("OCIO");
    EXPECT_EQ(resolve_color_config(desc.config), dir / "scene.ocio");
    EXPECT_EQ(resolve_color_config("").filename(), "config.ocio");
}

}  // namespace yuz
