// Lip lines in a rendered frame: on a wet lower lip seen in close-up under a broad light, the
// furrows break the highlight along the lip into short pieces, and a lip with them under a
// uniform sky still reflects no more than it receives.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/renderer.h"
#include "test_scenes.h"

namespace yuz::render {
namespace {

// A square in the plane z = 0, facing +z (as the middle of a lower lip faces the camera), of
// half size `half` mm, smooth-shaded, its rest positions where it stands.
PosedMesh lip_patch(float half, int n) {
    PosedMesh mesh;
    mesh.part = "lips";
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const float x = -half + 2 * half * static_cast<float>(i) / n;
            const float y = -half + 2 * half * static_cast<float>(j) / n;
            mesh.positions.emplace_back(x, y, 0.0f);
            mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
        }
    }
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const unsigned a = static_cast<unsigned>(j * (n + 1) + i);
            const unsigned b = a + 1, c = a + static_cast<unsigned>(n + 1), d = c + 1;
            mesh.triangles.emplace_back(a, b, c);
            mesh.triangles.emplace_back(b, d, c);
        }
    }
    mesh.triangle_material.assign(mesh.triangles.size(), 0);
    mesh.reference = mesh.positions;
    return mesh;
}

// The default head's lips: wet, with the mouth's line 6 mm above the patch's middle (so the
// patch is the middle of the lower lip) and its corners 25 mm either side.
MaterialParams wet_lips(float lip_lines) {
    MaterialParams m;
    m.name = "lips";
    m.albedo = {0.40f, 0.21f, 0.19f};
    m.specular = 0.03f;
    m.roughness = 0.35f;
    m.clearcoat = 0.35f;
    m.lip_lines = lip_lines;
    m.lip_line_spacing = 0.7f;
    m.mouth_centre = {0.0f, 6.0f, 0.0f};
    m.mouth_half_width = 25.0f;
    return m;
}

// 10 mm of lip from 100 mm away, 64 pixels across (4.5 pixels a furrow).
SceneDesc close_up(int spp) {
    SceneDesc s;
    s.camera.position = {0, 0, 100};
    s.camera.look_at = {0, 0, 0};
    s.camera.up = {0, 1, 0};
    s.camera.fov_degrees = 2 * std::atan(5.0 / 100.0) * 180 / M_PI;
    s.render.width = s.render.height = 64;
    s.render.spp = spp;
    s.render.max_depth = 2;
    s.render.filter = PixelFilter::Box;
    s.render.filter_radius = 0.5;
    s.render.shutter_degrees = 0;
    return s;
}

PosedHead one_patch(const MaterialParams& m) {
    PosedHead head;
    head.meshes.push_back(lip_patch(8.0f, 32));
    head.materials.push_back(m);
    return head;
}

// How much the green channel changes from one pixel to the next along each row (along the
// lip), against how much from one row to the next (along the furrows), as mean absolute steps.
struct Steps {
    double along_lip = 0, along_furrows = 0, mean = 0;
};
Steps steps_of(const FrameBuffer& fb, int size) {
    Steps s;
    auto g = [&](int x, int y) { return fb.beauty[4 * (static_cast<std::size_t>(y) * size + x) + 1]; };
    int n = 0;
    for (int y = 8; y < size - 8; ++y) {
        for (int x = 8; x < size - 8; ++x) {
            s.along_lip += std::abs(g(x + 1, y) - g(x, y));
            s.along_furrows += std::abs(g(x, y + 1) - g(x, y));
            s.mean += g(x, y);
            ++n;
        }
    }
    s.along_lip /= n;
    s.along_furrows /= n;
    s.mean /= n;
    return s;
}

TEST(LipLinesRender, BreakTheHighlightAlongTheLip) {
    // A broad light straight behind the camera: without furrows the whole patch is one even
    // highlight.
    SceneDesc scene = close_up(128);
    LightDesc light;
    light.type = LightType::Rect;
    light.position = {-20, -20, 140};
    light.u = {0, 40, 0};
    light.v = {40, 0, 0};  // u x v = -z: faces the patch below
    light.intensity = 4;
    scene.lights.push_back(light);
    Renderer renderer;
    PosedHead smooth = one_patch(wet_lips(0.0f)), furrowed = one_patch(wet_lips(0.3f));
    const Steps a = steps_of(renderer.render_frame({&smooth, 1}, scene, 0), 64);
    const Steps b = steps_of(renderer.render_frame({&furrowed, 1}, scene, 0), 64);
    ASSERT_GT(a.mean, 0.0);
    ASSERT_GT(b.mean, 0.0);
    // Across the furrows the highlight comes and goes from pixel to pixel, several times more
    // than the plain lip's noise (for their mean light); along the furrows much less. The
    // furrows' walls turn much of the light away from the camera: less on average, not more.
    const double plain = a.along_lip / a.mean, lined = b.along_lip / b.mean;
    RecordProperty("step_along_the_lip_smooth", std::to_string(plain));
    RecordProperty("step_along_the_lip_furrowed", std::to_string(lined));
    RecordProperty("step_along_the_furrows", std::to_string(b.along_furrows / b.mean));
    EXPECT_GT(lined, 3 * plain) << "plain " << plain << ", lined " << lined;
    EXPECT_GT(b.along_lip, 1.5 * b.along_furrows)
        << b.along_lip << " along the lip, " << b.along_furrows << " along the furrows";
    EXPECT_LT(b.mean, a.mean);
}

TEST(LipLinesRender, AddNoEnergyUnderAUniformSky) {
    // White lips with the steepest furrows under a sky of radiance 1, seen from in front: what
    // leaves is at most what arrives.
    MaterialParams m = wet_lips(1.0f);
    m.albedo = glm::vec3(1.0f);
    m.clearcoat = 1.0f;
    PosedHead head = one_patch(m);
    SceneDesc scene = close_up(64);
    scene.render.width = scene.render.height = 24;
    scene.render.max_depth = 20;
    scene.lights.push_back(test::uniform_environment(1.0));
    Renderer renderer;
    const FrameBuffer fb = renderer.render_frame({&head, 1}, scene, 0);
    double sum = 0;
    for (std::size_t i = 0; i < fb.beauty.size(); i += 4) sum += fb.beauty[i + 1];
    const double mean = sum / static_cast<double>(fb.beauty.size() / 4);
    EXPECT_LE(mean, 1.01);
    EXPECT_GT(mean, 0.9);
}

}  // namespace
}  // namespace yuz::render
