#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "core/hash.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace yuz::render {
namespace {

double mean_of(const FrameBuffer& fb, int channel) {
    double sum = 0;
    for (std::size_t i = 0; i < fb.beauty.size(); i += 4) sum += fb.beauty[i + channel];
    return sum / (fb.beauty.size() / 4);
}

PosedHead one_mesh(PosedMesh mesh, MaterialParams material) {
    PosedHead head;
    head.meshes.push_back(std::move(mesh));
    head.materials.push_back(std::move(material));
    return head;
}

TEST(Furnace, WhiteDiffuseBoxUnderUniformSkyGivesExactlyTheSky) {
    // Looking into an open box: light bounces many times inside, yet with white walls every
    // pixel must be the sky's radiance exactly (to noise). 96 samples: with the sky sampled
    // cosine-weighted, inside a white box the pixels spread about 6% wider than with the
    // uniform hemisphere (RMS 0.047 against 0.044 at 64 spp), the farthest at 0.21 at 64 spp.
    PosedHead head = one_mesh(test::make_open_box(), test::white_lambert());
    SceneDesc scene = test::looking_down(3.0, 30, 24, 96, 200);
    scene.lights.push_back(test::uniform_environment(0.5));
    Renderer renderer;
    FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    EXPECT_NEAR(mean_of(fb, 0), 0.5, 0.004);
    for (std::size_t i = 0; i < fb.beauty.size(); i += 4) {
        ASSERT_NEAR(fb.beauty[i + 1], 0.5, 0.2) << "pixel " << i / 4;
    }
    EXPECT_EQ(fb.bad_samples, 0u);
}

TEST(Furnace, HeadMaterialsNeverAddEnergy) {
    // Skin (wrap), wet lips, cornea coat, shiny teeth, skin that scatters light under its
    // surface, all with white albedo: at most the sky.
    std::vector<MaterialParams> materials(5, test::white_lambert());
    materials[0].wrap = 0.3f;
    materials[0].specular = 0.028f;
    materials[0].roughness = 0.45f;
    materials[1].specular = 0.04f;
    materials[1].roughness = 0.12f;
    materials[2].clearcoat = 1;
    materials[2].specular = 0.04f;
    materials[3].specular = 0.3f;
    materials[3].roughness = 0.3f;
    materials[4].specular = 0.028f;
    materials[4].roughness = 0.45f;
    materials[4].subsurface_radius = glm::vec3(0.06f, 0.03f, 0.02f);
    for (const MaterialParams& m : materials) {
        PosedHead head = one_mesh(test::make_open_box(), m);
        SceneDesc scene = test::looking_down(3.0, 30, 16, 64, 100);
        scene.lights.push_back(test::uniform_environment(1.0));
        Renderer renderer;
        FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
        EXPECT_LE(mean_of(fb, 1), 1.01);
        EXPECT_GT(mean_of(fb, 1), 0.5);
    }
}

// Irradiance at a point below the centre of a parallel a x b rectangle at height h, per unit
// radiance: pi times the sum of the four corner form factors.
double rect_irradiance_per_radiance(double a, double b, double h) {
    double x = a / 2 / h, y = b / 2 / h;
    double corner = (x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
                     y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y))) /
                    (2 * M_PI);
    return M_PI * 4 * corner;
}

TEST(DirectLighting, AreaLightOverADiffuseFloorMatchesTheFormFactor) {
    MaterialParams grey = test::white_lambert("grey");
    grey.albedo = glm::vec3(0.6f);
    PosedHead head = one_mesh(test::make_floor(50, 0, 4), grey);
    SceneDesc scene = test::looking_down(6.0, 1.0, 4, 256, 1);
    LightDesc light;
    light.type = LightType::Rect;
    light.position = {0, 2, 0};
    light.u = {1.5, 0, 0};
    light.v = {0, 0, 1.0};  // u x v = -y: faces the floor
    light.intensity = 10;
    scene.lights.push_back(light);
    Renderer renderer;
    FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    double expected = 0.6 / M_PI * 10 * rect_irradiance_per_radiance(1.5, 1.0, 2.0);
    EXPECT_NEAR(mean_of(fb, 0), expected, 0.005 * expected);
}

SceneDesc mis_scene() {
    SceneDesc scene = test::looking_down(4.0, 40, 24, 64, 3);
    LightDesc sphere;
    sphere.type = LightType::Sphere;
    sphere.position = {1.0, 1.5, 0.5};
    sphere.radius = 0.4;
    sphere.intensity = 6;
    scene.lights.push_back(sphere);
    scene.lights.push_back(test::uniform_environment(0.3));
    return scene;
}

// A 40x30 frame of `scene` at `spp`: enough pixels to cover sky, box and light.
SceneDesc small_frame(SceneDesc scene, int spp) {
    scene.render.width = 40;
    scene.render.height = 30;
    scene.render.spp = spp;
    return scene;
}

PosedHead glossy_box() {
    MaterialParams glossy = test::white_lambert("glossy");
    glossy.albedo = glm::vec3(0.5f);
    glossy.specular = 0.3f;
    glossy.roughness = 0.4f;
    return one_mesh(test::make_open_box(), glossy);
}

TEST(Mis, SameMeanAsLightOnlyAndBsdfOnlySampling) {
    PosedHead head = glossy_box();
    SceneDesc scene = mis_scene();
    Renderer renderer;
    renderer.prepare({&head, 1}, scene);
    RenderOptions options;
    double mis = mean_of(renderer.render(0, options), 0);
    options.strategy = Strategy::LightOnly;
    double light = mean_of(renderer.render(0, options), 0);
    options.strategy = Strategy::BsdfOnly;
    double bsdf = mean_of(renderer.render(0, options), 0);
    EXPECT_NEAR(light, mis, 0.015 * mis);
    EXPECT_NEAR(bsdf, mis, 0.03 * mis);
}

// Camera rays that meet nothing take a short way (no call into the path loop) unless rays are
// recorded, and the first vertices of those that hit are worked out with their sun's shadow
// rays in packets; recording every sample sends them all the long way, one ray at a time, and
// the frame must not change.
TEST(Render, CameraRaysThatMissGiveWhatTheFullPathGives) {
    PosedHead head = glossy_box();
    SceneDesc scene = mis_scene();  // the sphere light is in view, the box's corners show sky
    scene.lights.push_back(test::uniform_environment(0.07));  // two skies: their order counts
    LightDesc sun;
    sun.type = LightType::Distant;
    sun.direction = {0.3, -1, 0.2};
    sun.intensity = 2;
    scene.lights.push_back(sun);
    // A sun of no angular size is a delta light, whose first-vertex shadow rays go in packets
    // (the one above, half a degree across, is sampled as a cone, one ray at a time).
    LightDesc point_sun = sun;
    point_sun.direction = {-0.4, -1, 0.1};
    point_sun.angle_degrees = 0;
    scene.lights.push_back(point_sun);
    scene = small_frame(scene, 4);
    Renderer renderer;
    renderer.prepare({&head, 1}, scene);
    RenderOptions quick, full;
    std::vector<RecordedRay> rays;
    full.record_samples = scene.render.spp;
    full.recorded = &rays;
    FrameBuffer a = renderer.render(1, quick);
    FrameBuffer b = renderer.render(1, full);
    EXPECT_FALSE(rays.empty());
    std::size_t sky_pixels = 0;
    for (std::size_t i = 3; i < a.beauty.size(); i += 4) sky_pixels += a.beauty[i] == 0.0f;
    EXPECT_GT(sky_pixels, 20u);
    ASSERT_EQ(a.beauty.size(), b.beauty.size());
    EXPECT_EQ(0, std::memcmp(a.beauty.data(), b.beauty.data(), a.beauty.size() * sizeof(float)));
}

TEST(Determinism, OneAndTwoThreadsGiveTheSameFrameBitForBit) {
    PosedHead head = glossy_box();
    PosedSphere eye;
    eye.part = "eye";
    eye.center = {0.3f, -0.4f, 0.2f};
    eye.radius = 0.3f;
    head.spheres.push_back(eye);
    SceneDesc scene = small_frame(mis_scene(), 8);
    Renderer renderer;
    renderer.prepare({&head, 1}, scene);
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    two.tile_size = 8;
    FrameBuffer a = renderer.render(3, one);
    FrameBuffer b = renderer.render(3, two);
    ASSERT_EQ(a.beauty.size(), b.beauty.size());
    EXPECT_EQ(0, std::memcmp(a.beauty.data(), b.beauty.data(), a.beauty.size() * sizeof(float)));
    ASSERT_EQ(a.aovs.size(), b.aovs.size());
    for (std::size_t i = 0; i < a.aovs.size(); ++i) {
        EXPECT_EQ(0, std::memcmp(a.aovs[i].pixels.data(), b.aovs[i].pixels.data(),
                                 a.aovs[i].pixels.size() * sizeof(float)))
            << a.aovs[i].name;
    }
    for (std::size_t i = 0; i < a.cryptomattes.size(); ++i) {
        EXPECT_EQ(a.cryptomattes[i].ids, b.cryptomattes[i].ids);
        EXPECT_EQ(a.cryptomattes[i].coverage, b.cryptomattes[i].coverage);
    }
    // A different frame number draws different samples.
    FrameBuffer c = renderer.render(4, one);
    EXPECT_NE(0, std::memcmp(a.beauty.data(), c.beauty.data(), a.beauty.size() * sizeof(float)));
}

TEST(Output, AovsLayersAndCryptomatteDescribeWhatIsSeen) {
    PosedHead head = glossy_box();
    PosedSphere eye;
    eye.part = "eye";
    eye.center = {0, -0.5f, 0};
    eye.radius = 0.3f;
    head.spheres.push_back(eye);
    SceneDesc scene = mis_scene();
    scene.render.width = scene.render.height = 32;
    scene.render.spp = 16;
    Renderer renderer;
    FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    auto layer = [&](const std::string& name) -> const AovLayer& {
        for (const AovLayer& l : fb.aovs) {
            if (l.name == name) return l;
        }
        throw std::runtime_error("no layer " + name);
    };
    std::size_t centre = 16 * 32 + 16;
    // The sphere is seen at the centre: its normal faces the camera (+y), its depth < floor's.
    EXPECT_NEAR(layer("N").pixels[3 * centre + 1], 1.0f, 0.05f);
    EXPECT_NEAR(layer("Z").pixels[centre], 4.2f, 0.05f);
    EXPECT_NEAR(layer("P").pixels[3 * centre + 1], -0.2f, 0.05f);
    EXPECT_NEAR(layer("albedo").pixels[3 * centre], 0.5f, 1e-4f);
    EXPECT_EQ(fb.cryptomattes[0].name, "CryptoObject");
    EXPECT_EQ(fb.cryptomattes[0].ids[centre * 6], murmur3_32("eye"));
    EXPECT_NEAR(fb.cryptomattes[0].coverage[centre * 6], 1.0f, 1e-6f);
    EXPECT_EQ(fb.cryptomattes[1].ids[centre * 6], murmur3_32("glossy"));
    // Light layers of the parts add up to the beauty where nothing emits directly.
    for (std::size_t i : {centre, std::size_t{12 * 32 + 10}}) {
        double sum = 0;
        for (const AovLayer& l : fb.aovs) {
            if (l.name.starts_with("diffuse_") || l.name.starts_with("specular_")) {
                sum += l.pixels[3 * i];
            }
        }
        EXPECT_NEAR(sum, fb.beauty[4 * i], 1e-4 * (1 + fb.beauty[4 * i]));
        EXPECT_FLOAT_EQ(fb.beauty[4 * i + 3], 1.0f);
    }
    EXPECT_EQ(fb.world_to_camera.size(), 16u);
}

TEST(Output, OnlyTheRequestedLayersAreMadeWithTheSamePixels) {
    // A frame asked for Z and the specular layers computes just those, and they (and the
    // beauty) are bit for bit what a frame of every layer holds.
    PosedHead head = glossy_box();
    SceneDesc scene = mis_scene();
    scene.render.width = scene.render.height = 24;
    scene.render.spp = 8;
    Renderer renderer;
    FrameBuffer all = renderer.render_frame({&head, 1}, scene, 0);
    scene.output.aovs = {"specular", "Z"};
    scene.output.cryptomatte = false;
    FrameBuffer some = renderer.render_frame({&head, 1}, scene, 0);
    std::vector<std::string> names;
    for (const AovLayer& l : some.aovs) names.push_back(l.name);
    EXPECT_EQ(names, (std::vector<std::string>{"Z", "specular_box"}));
    EXPECT_TRUE(some.cryptomattes.empty());
    ASSERT_EQ(some.beauty.size(), all.beauty.size());
    EXPECT_EQ(
        0, std::memcmp(some.beauty.data(), all.beauty.data(), all.beauty.size() * sizeof(float)));
    for (const AovLayer& l : some.aovs) {
        auto same = std::find_if(all.aovs.begin(), all.aovs.end(),
                                 [&](const AovLayer& a) { return a.name == l.name; });
        ASSERT_NE(same, all.aovs.end()) << l.name;
        ASSERT_EQ(l.pixels.size(), same->pixels.size()) << l.name;
        EXPECT_EQ(
            0, std::memcmp(l.pixels.data(), same->pixels.data(), l.pixels.size() * sizeof(float)))
            << l.name;
    }

    // Beauty only: no layer at all, the same beauty.
    scene.output.aovs.clear();
    FrameBuffer bare = renderer.render_frame({&head, 1}, scene, 0);
    EXPECT_TRUE(bare.aovs.empty());
    EXPECT_EQ(
        0, std::memcmp(bare.beauty.data(), all.beauty.data(), all.beauty.size() * sizeof(float)));
}

// One patterned iris sphere at the origin, radius 0.3, its disc (radius 0.25) facing +y: the
// camera of test::looking_down.
PosedHead iris_sphere() {
    MaterialParams iris = test::white_lambert("iris");
    iris.albedo = glm::vec3(0.5f);
    iris.iris_pattern = 0.7f;
    PosedHead head;
    head.materials.push_back(iris);
    PosedSphere sphere;
    sphere.part = "eye_left_iris";
    sphere.radius = 0.3f;
    sphere.axis = {0, 1, 0};
    sphere.disc_radius = 0.25f;
    head.spheres.push_back(sphere);
    return head;
}

TEST(IrisPattern, TheIrisDiscShowsItsRingAndFibresInTheAlbedo) {
    // An iris sphere facing the camera: on its disc the albedo layer darkens toward the limbus
    // and varies around the disc; without a disc the same sphere is one flat colour. Each
    // pixel's place on the disc is read from its position layer.
    PosedHead head = iris_sphere();
    SceneDesc scene = test::looking_down(4.0, 10, 64, 4, 1);
    scene.lights.push_back(test::uniform_environment(0.5));
    scene.output.aovs = {"albedo", "P"};
    Renderer renderer;
    auto rings = [&](const FrameBuffer& fb, float lo, float hi) {
        std::vector<float> albedo;
        for (std::size_t i = 0; i < fb.aovs[1].pixels.size() / 3; ++i) {
            const float* p = &fb.aovs[1].pixels[3 * i];
            const float rho = std::sqrt(p[0] * p[0] + p[2] * p[2]) / 0.25f;
            if (fb.beauty[4 * i + 3] == 1.0f && rho >= lo && rho < hi)
                albedo.push_back(fb.aovs[0].pixels[3 * i + 1]);
        }
        return albedo;
    };
    auto mean = [](const std::vector<float>& v) {
        return std::accumulate(v.begin(), v.end(), 0.0f) / static_cast<float>(v.size());
    };
    FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    const std::vector<float> limbus = rings(fb, 0.9f, 0.98f), middle = rings(fb, 0.5f, 0.75f);
    ASSERT_GT(limbus.size(), 20u);
    ASSERT_GT(middle.size(), 50u);
    EXPECT_LT(mean(limbus), 0.75f * mean(middle));
    const auto [lo, hi] = std::minmax_element(middle.begin(), middle.end());
    EXPECT_GT(*hi - *lo, 0.1f * mean(middle));

    head.spheres[0].disc_radius = 0;
    FrameBuffer flat = renderer.render_frame({&head, 1}, scene, 0);
    for (float a : rings(flat, 0.0f, 1.0f)) ASSERT_NEAR(a, 0.5f, 1e-4f);
}

TEST(IrisPattern, TurnsWithTheGazeNotWithTheCamera) {
    // The iris's line of sight and the camera turned together by 30 degrees about x see the
    // same pattern; the camera turned alone sees another part of it.
    PosedHead head = iris_sphere();
    SceneDesc scene = test::looking_down(4.0, 10, 48, 4, 1);
    scene.lights.push_back(test::uniform_environment(0.5));
    scene.output.aovs = {"albedo"};
    const double turn = 30.0 * 3.14159265358979 / 180.0;
    const double c = std::cos(turn), s = std::sin(turn);
    auto albedo = [&](bool turn_eye, bool turn_camera) {
        head.spheres[0].axis = turn_eye
                                   ? glm::vec3(0.0f, static_cast<float>(c), static_cast<float>(s))
                                   : glm::vec3(0, 1, 0);
        SceneDesc sc = scene;
        if (turn_camera) {
            sc.camera.position = Vec3d{0, 4 * c, 4 * s};
            sc.camera.up = Vec3d{0, s, -c};
        }
        Renderer renderer;
        return renderer.render_frame({&head, 1}, sc, 0).aovs[0].pixels;
    };
    auto mean_difference = [](const std::vector<float>& a, const std::vector<float>& b) {
        double d = 0;
        for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
        return d / static_cast<double>(a.size());
    };
    const std::vector<float> ahead = albedo(false, false);
    EXPECT_LT(mean_difference(ahead, albedo(true, true)), 0.002);
    EXPECT_GT(mean_difference(ahead, albedo(false, true)), 0.005);
}

TEST(BadSamples, NonFiniteLightIsCountedAndNeverWritten) {
    PosedHead head = glossy_box();
    SceneDesc scene = mis_scene();
    scene.render.width = scene.render.height = 8;
    scene.render.spp = 4;
    scene.lights[0].intensity = std::numeric_limits<double>::infinity();
    Renderer renderer;
    FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    EXPECT_GT(fb.bad_samples, 0u);
    for (float v : fb.beauty) ASSERT_TRUE(std::isfinite(v));
    std::string message = describe_bad_samples(renderer.stats());
    EXPECT_NE(message.find("--debug-pixel"), std::string::npos) << message;
}

TEST(MotionBlur, MovingSphereSmearsAcrossTheShutter) {
    PosedHead a;
    a.materials.push_back(test::white_lambert());
    PosedSphere s;
    s.part = "ball";
    s.center = {-0.5f, 0, 0};
    s.radius = 0.2f;
    a.spheres.push_back(s);
    PosedHead b = a;
    b.spheres[0].center = {0.5f, 0, 0};
    SceneDesc scene = test::looking_down(4.0, 40, 32, 32, 1);
    scene.lights.push_back(test::uniform_environment(1.0));
    Renderer renderer;
    std::vector<PosedHead> poses{a, b};
    FrameBuffer fb = renderer.render_frame(poses, scene, 0);
    // Coverage along the path is partial everywhere between the two positions.
    int row = 16;
    float mid = fb.beauty[4 * (row * 32 + 16) + 3];
    EXPECT_GT(mid, 0.1f);
    EXPECT_LT(mid, 0.6f);
}

TEST(Hair, StrandsAreTracedShadedAndMattedAsTheirPart) {
    // A dark strand of radius 0.1 lying along x over a white floor, seen from above.
    PosedHead head = one_mesh(test::make_floor(2, 0, 4), test::white_lambert());
    MaterialParams hair;
    hair.name = "lash";
    hair.albedo = glm::vec3(0.02f);
    hair.specular = 0.04f;
    head.materials.push_back(hair);
    PosedCurves strand;
    strand.part = "eyelashes";
    strand.material = 1;
    strand.points_per_strand = 3;
    for (float z : {0.0f, 0.9f})  // two strands: rows 16 and about 26 of the image
        for (float x : {-2.0f, 0.0f, 2.0f}) strand.points.emplace_back(x, 0.15f, z, 0.1f);
    head.curves.push_back(strand);
    SceneDesc scene = test::looking_down(4.0, 40, 32, 16, 2);
    scene.lights.push_back(test::uniform_environment(1.0));
    scene.output.cryptomatte = true;
    Renderer renderer;
    FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    const std::size_t on = 16 * 32 + 10, off = 4 * 32 + 10;
    EXPECT_LT(fb.beauty[4 * on], 0.3f * fb.beauty[4 * off]);
    EXPECT_GT(fb.beauty[4 * off], 0.5f);
    EXPECT_EQ(fb.cryptomattes[0].ids[on * 6], murmur3_32("eyelashes"));
    EXPECT_EQ(fb.cryptomattes[1].ids[on * 6], murmur3_32("lash"));
    EXPECT_EQ(fb.cryptomattes[0].ids[off * 6], murmur3_32("floor"));
    // Each strand its own shade of the material's colour, within 30% of it.
    const AovLayer& albedo = fb.aovs[0];
    ASSERT_EQ(albedo.name, "albedo");
    const std::size_t other = 26 * 32 + 10;
    ASSERT_EQ(fb.cryptomattes[0].ids[other * 6], murmur3_32("eyelashes"));
    const float a = albedo.pixels[3 * on + 1], b = albedo.pixels[3 * other + 1];
    EXPECT_NE(a, b);
    for (float v : {a, b}) {
        EXPECT_GT(v, 0.7f * 0.02f - 1e-6f);
        EXPECT_LT(v, 1.3f * 0.02f + 1e-6f);
    }
}

TEST(Complexion, AMeshTintScalesTheAlbedoAndNeverLiftsItOverOne) {
    // A floor whose per-vertex tint rises in red and falls in green along x: the albedo layer
    // is the material's albedo times the tint at each pixel's point (read from its position
    // layer), the red held at 1 where the product would pass it. Without the tint, one colour.
    MaterialParams skin = test::white_lambert("skin");
    skin.albedo = {0.9f, 0.4f, 0.3f};
    PosedMesh floor = test::make_floor(2, 0, 4);
    const auto tint_at = [](float x) { return glm::vec3(1 + 0.15f * x, 1 - 0.1f * x, 1); };
    for (const glm::vec3& p : floor.positions) floor.tint.push_back(tint_at(p.x));
    PosedHead head = one_mesh(floor, skin);
    SceneDesc scene = test::looking_down(4.0, 40, 32, 4, 1);
    scene.lights.push_back(test::uniform_environment(0.5));
    scene.output.aovs = {"albedo", "P"};
    Renderer renderer;
    const FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    int checked = 0, clamped = 0;
    for (std::size_t i = 0; i < fb.aovs[1].pixels.size() / 3; ++i) {
        const float x = fb.aovs[1].pixels[3 * i];
        const float* a = &fb.aovs[0].pixels[3 * i];
        const glm::vec3 want = skin.albedo * tint_at(x);
        EXPECT_NEAR(a[1], want.g, 2e-3f) << "pixel " << i;
        EXPECT_NEAR(a[2], want.b, 2e-3f) << "pixel " << i;
        if (std::abs(want.r - 1.0f) < 0.02f) continue;  // a pixel across the clamp's kink
        EXPECT_NEAR(a[0], std::min(want.r, 1.0f), 2e-3f) << "pixel " << i;
        EXPECT_LE(a[0], 1.0f);
        ++checked;
        clamped += want.r > 1.0f;
    }
    EXPECT_GT(checked, 800);
    EXPECT_GT(clamped, 20);

    head.meshes[0].tint.clear();
    const FrameBuffer plain = renderer.render_frame({&head, 1}, scene, 0);
    for (std::size_t i = 0; i < plain.aovs[0].pixels.size() / 3; ++i)
        EXPECT_NEAR(plain.aovs[0].pixels[3 * i], 0.9f, 1e-5f) << "pixel " << i;
}

TEST(DebugPixel, LogsThePathsOfOnePixel) {
    PosedHead head = glossy_box();
    SceneDesc scene = mis_scene();
    scene.render.spp = 2;
    Renderer renderer;
    renderer.prepare({&head, 1}, scene);
    RenderOptions options;
    options.debug_pixel = glm::ivec2(12, 12);
    char* text = nullptr;
    std::size_t size = 0;
    std::FILE* log = open_memstream(&text, &size);
    options.debug_log = log;
    FrameBuffer fb = renderer.render(0, options);
    std::fclose(log);
    std::string out(text, size);
    std::free(text);
    EXPECT_NE(out.find("pixel 12,12"), std::string::npos);
    EXPECT_NE(out.find("sample 1"), std::string::npos);
    EXPECT_NE(out.find("vertex 0"), std::string::npos);
    EXPECT_EQ(renderer.stats().paths, 2u);
}

}  // namespace
}  // namespace yuz::render
