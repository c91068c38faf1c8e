#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "accel/accel_scene.h"
#include "render/frame_scene.h"
#include "render/renderer.h"
#include "render/subsurface.h"
#include "test_scenes.h"

namespace yuz::render {
namespace {

TEST(DiffusionProfile, SampledRadiiFollowTheirDensityAndTheProfileSumsToOne) {
    const DiffusionProfile p = DiffusionProfile::make(0.6f, 1.0f);
    // The profile over the plane and the radius density both integrate to one inside r_max.
    double plane = 0, radius = 0;
    const int steps = 200000;
    const double dr = p.r_max / steps;
    for (int i = 0; i < steps; ++i) {
        const double r = (i + 0.5) * dr;
        plane += p.eval(static_cast<float>(r)) * 2 * M_PI * r * dr;
        radius += p.pdf_radius(static_cast<float>(r)) * dr;
    }
    EXPECT_NEAR(plane, 1.0, 2e-3);
    EXPECT_NEAR(radius, 1.0, 2e-3);

    // Chi-square of sampled radii in 40 bins against the density.
    const int bins = 40, samples = 400000;
    std::vector<double> observed(bins, 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (int i = 0; i < samples; ++i) {
        const float r = p.sample_radius(uniform(rng));
        ASSERT_GE(r, 0.0f);
        ASSERT_LT(r, p.r_max);
        observed[static_cast<std::size_t>(
            std::min(bins - 1, static_cast<int>(r / p.r_max * bins)))] += 1;
    }
    double chi2 = 0;
    for (int b = 0; b < bins; ++b) {
        double expected = 0;
        const int sub = 1000;
        for (int k = 0; k < sub; ++k) {
            const double r = (b + (k + 0.5) / sub) * p.r_max / bins;
            expected += p.pdf_radius(static_cast<float>(r)) * p.r_max / bins / sub;
        }
        expected *= samples;
        chi2 += (observed[b] - expected) * (observed[b] - expected) / expected;
    }
    // 39 degrees of freedom: the 99.9th percentile is about 72.
    EXPECT_LT(chi2, 72.0);
}

double mean_of(const FrameBuffer& fb, int channel) {
    double sum = 0;
    for (std::size_t i = 0; i < fb.beauty.size(); i += 4) sum += fb.beauty[i + channel];
    return sum / static_cast<double>(fb.beauty.size() / 4);
}

MaterialParams skin_like(bool under, glm::vec3 mfp) {
    MaterialParams m = test::white_lambert("skin");
    m.albedo = glm::vec3(0.8f, 0.5f, 0.4f);
    m.specular = 0.03f;
    m.roughness = 0.4f;
    if (under) m.subsurface_radius = mfp;
    return m;
}

TEST(Subsurface, FlatSkinReflectsWhatLambertWouldUnderAUniformSky) {
    // On a plane wide against the scattering distance, light leaving elsewhere still leaves:
    // the mean colour must be that of the same material without scattering.
    auto render = [](bool under) {
        PosedHead head;
        head.meshes.push_back(test::make_floor(50, 0, 8));
        head.materials.push_back(skin_like(under, glm::vec3(0.3f, 0.1f, 0.05f)));
        SceneDesc scene = test::looking_down(6.0, 20, 24, 128, 2);
        scene.lights.push_back(test::uniform_environment(1.0));
        Renderer renderer;
        return renderer.render_frame({&head, 1}, scene, 0);
    };
    const FrameBuffer plain = render(false), under = render(true);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(mean_of(under, c), mean_of(plain, c), 0.01 * mean_of(plain, c))
            << "channel " << c;
    }
    EXPECT_EQ(under.bad_samples, 0u);
}

// Two sheets of one scattering mesh facing each other across a thin air gap, as closed lips
// or a closed eye's seam do: the lower one at y = 0 facing up, the upper at y = gap facing down.
PosedMesh slit(float half, float gap, int n) {
    PosedMesh lower = test::make_floor(half, 0, n, "slit");
    PosedMesh upper = test::make_floor(half, gap, n);
    PosedMesh mesh = lower;
    const auto base = static_cast<unsigned>(mesh.positions.size());
    for (const glm::vec3& p : upper.positions) mesh.positions.push_back(p);
    for (std::size_t k = 0; k < upper.normals.size(); ++k) mesh.normals.emplace_back(0, -1, 0);
    for (const glm::uvec3& t : upper.triangles)
        mesh.triangles.emplace_back(base + t.x, base + t.z, base + t.y);  // facing down
    mesh.triangle_material.assign(mesh.triangles.size(), 0);
    return mesh;
}

// The mean weight of exits drawn from an entry in the middle of the lower sheet (a miss
// counts as nothing): the share of the light that entered there that leaves somewhere, per
// channel; and the share of exits found on the upper sheet.
struct ExitMean {
    glm::dvec3 weight{0.0};
    glm::dvec3 variance{0.0};  // of the weight, per channel
    double across = 0;
};
ExitMean mean_exit_from_the_lower_sheet(float gap, const glm::vec3& mfp,
                                        const Color& channel_weight = Color(1.0f)) {
    PosedHead head;
    head.meshes.push_back(gap > 0 ? slit(40, gap, 16) : test::make_floor(40, 0, 16, "slit"));
    head.materials.push_back(skin_like(true, mfp));
    SceneDesc desc = test::looking_down(6.0, 20, 8, 1, 1);
    EnvironmentCache environments;
    const FrameScene scene = make_frame_scene({&head, 1}, desc, environments);
    accel::AccelScene accel;
    accel.update(geometry_input(scene));

    accel::Ray down;
    down.origin = {0.3f, gap > 0 ? 0.5f * gap : 1.0f, -0.2f};
    down.direction = {0, -1, 0};
    const accel::Hit hit = accel.intersect(down);
    EXPECT_TRUE(hit.hit());
    const SurfacePoint entry = surface_point(scene, hit, down, false);
    const SubsurfaceQuery query{.scene = &scene,
                                .accel = &accel,
                                .mesh = hit.index,
                                .albedo = Color(0.8f, 0.5f, 0.4f),
                                .mean_free_path = mfp,
                                .triangle = hit.primitive,
                                .channel_weight = channel_weight};

    ExitMean mean;
    glm::dvec3 square(0.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    const int samples = 400000;
    std::uint32_t rays = 0;
    for (int i = 0; i < samples; ++i) {
        const glm::vec2 u1(uniform(rng), uniform(rng)), u2(uniform(rng), uniform(rng));
        const auto exit = sample_subsurface_exit(query, entry, kAnyChannel, u1, u2, rays);
        if (!exit) continue;
        const glm::dvec3 w(exit->weight.r, exit->weight.g, exit->weight.b);
        mean.weight += w;
        square += w * w;
        if (exit->sp.p.y > 0.5f * gap) mean.across += 1;
    }
    mean.weight /= samples;
    mean.variance = square / double(samples) - mean.weight * mean.weight;
    mean.across /= samples;
    return mean;
}

TEST(Subsurface, NoLightCrossesAnAirGapBetweenTwoSkinSurfaces) {
    // Light under the lower lip cannot leave through the upper lip across the slit between
    // them: from skin facing skin 0.05 mm away, as much light leaves as from open skin (the
    // albedo), none of it on the far side. Before, the probe's chords found the far side as
    // often as the near one and the slit reflected nearly twice its albedo; light bouncing
    // in it gained at every bounce, red specks along closed lips and eyes.
    const glm::vec3 mfp(0.7f, 0.4f, 0.3f);
    const ExitMean open = mean_exit_from_the_lower_sheet(0, mfp);
    const ExitMean closed = mean_exit_from_the_lower_sheet(0.05f, mfp);
    const glm::dvec3 albedo(0.8, 0.5, 0.4);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(open.weight[c], albedo[c], 0.02 * albedo[c]) << "channel " << c;
        EXPECT_NEAR(closed.weight[c], albedo[c], 0.02 * albedo[c]) << "channel " << c;
    }
    EXPECT_EQ(closed.across, 0.0);
}

TEST(Subsurface, LightBleedsRedIntoTheEdgeOfAShadow) {
    // Sunlight straight down on a floor, half of it shaded by a black board above the camera:
    // without scattering the shaded side is black; with it, light that entered the lit side
    // leaves just inside the shadow, red (the longest path) more than blue.
    auto render = [](bool under) {
        PosedHead head;
        head.meshes.push_back(test::make_floor(5, 0, 4));
        PosedMesh board = test::make_floor(1, 0.5f, 1, "board");
        for (glm::vec3& p : board.positions) p.x -= 1.0f;  // covers x < 0
        board.triangle_material.assign(board.triangles.size(), 1);
        head.meshes.push_back(board);
        head.materials.push_back(skin_like(under, glm::vec3(0.02f, 0.007f, 0.0035f)));
        MaterialParams black = test::white_lambert("black");
        black.albedo = glm::vec3(0.0f);
        head.materials.push_back(black);
        SceneDesc scene = test::looking_down(0.4, 40, 32, 64, 2);
        LightDesc sun;
        sun.type = LightType::Distant;
        sun.direction = {0, -1, 0};
        sun.angle_degrees = 0.1;
        sun.intensity = 3;
        scene.lights.push_back(sun);
        Renderer renderer;
        return renderer.render_frame({&head, 1}, scene, 0);
    };
    // Mean colour of the columns whose floor point lies at x in [x0, x1] (the image spans
    // x from -w to w, w = 0.4 tan 20 degrees; which side is which is read off the image).
    auto band = [](const FrameBuffer& fb, double x0, double x1, bool flip) {
        const double w = 0.4 * std::tan(20.0 * M_PI / 180.0);
        glm::dvec3 sum(0.0);
        int n = 0;
        for (int y = 0; y < fb.height; ++y) {
            for (int x = 0; x < fb.width; ++x) {
                double wx = -w + 2 * w * (x + 0.5) / fb.width;
                if (flip) wx = -wx;
                if (wx < x0 || wx > x1) continue;
                const float* px = &fb.beauty[4 * static_cast<std::size_t>(y * fb.width + x)];
                sum += glm::dvec3(px[0], px[1], px[2]);
                ++n;
            }
        }
        return sum / static_cast<double>(n);
    };
    const FrameBuffer plain = render(false), under = render(true);
    // The lit side is x > 0: find which way the image runs.
    const bool flip = band(plain, 0.05, 0.14, false).y < band(plain, -0.14, -0.05, false).y;
    const glm::dvec3 lit = band(plain, 0.05, 0.14, flip);
    const glm::dvec3 dark_plain = band(plain, -0.04, -0.005, flip);
    const glm::dvec3 dark_under = band(under, -0.04, -0.005, flip);
    ASSERT_GT(lit.x, 0.1);
    EXPECT_LT(dark_plain.x, 1e-3 * lit.x);
    EXPECT_GT(dark_under.x, 0.05 * lit.x) << "no red light inside the shadow's edge";
    EXPECT_GT(dark_under.x / lit.x, 3.0 * dark_under.z / lit.z) << "the bleed is not red";
    // Far inside the shadow, nothing comes through.
    EXPECT_LT(band(under, -0.14, -0.12, flip).x, 0.3 * dark_under.x);
}

TEST(Subsurface, APathCarryingMostlyRedProbesMostlyWithRedsReach) {
    // A path that comes to the skin after a bounce off the lips carries mostly red. Its exits
    // are drawn mostly from red's profile, the farthest-reaching: each channel's exit weight
    // still averages its albedo (flat skin reflects what Lambert would), and red's weight
    // varies less than when every channel's profile is drawn a third of the time, which spent
    // two thirds of a red path's exits on reaches that red light rarely ends at (red specks).
    const glm::vec3 mfp(0.7f, 0.4f, 0.3f);
    const glm::dvec3 albedo(0.8, 0.5, 0.4);
    const ExitMean even = mean_exit_from_the_lower_sheet(0, mfp);
    const ExitMean red = mean_exit_from_the_lower_sheet(0, mfp, Color(0.8f, 0.05f, 0.04f));
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(red.weight[c], albedo[c], 0.02 * albedo[c]) << "channel " << c;
    std::printf("red weight's variance: %.4f drawn evenly, %.4f drawn by the light carried\n",
                even.variance.r, red.variance.r);
    EXPECT_LT(red.variance.r, 0.5 * even.variance.r);
}

}  // namespace
}  // namespace yuz::render
