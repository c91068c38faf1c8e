#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/camera.h"
#include "render/pixel_filter.h"

namespace yuz::render {
namespace {

TEST(Camera, PinholeCentreRayLooksAtTheTargetAndFovSpansTheImage) {
    CameraDesc d;
    d.position = {0, 0, 10};
    d.fov_degrees = 90;
    Camera cam(d, 200, 100);
    CameraRay centre = cam.generate({100, 50}, {0.5f, 0.5f});
    EXPECT_NEAR(centre.direction.z, -1.0f, 1e-6f);
    // The top edge is 45 degrees up; the image is twice as wide as high.
    CameraRay top = cam.generate({100, 0}, {0.5f, 0.5f});
    EXPECT_NEAR(top.direction.y, std::sqrt(0.5f), 1e-5f);
    CameraRay right = cam.generate({200, 50}, {0.5f, 0.5f});
    EXPECT_NEAR(right.direction.x / -right.direction.z, 2.0f, 1e-5f);
}

TEST(Camera, FocalLengthOverFilmBackGivesTheFieldOfView) {
    CameraDesc d;
    d.focal_length_mm = 50;
    d.film_back_mm = 24;
    Camera cam(d, 64, 64);
    EXPECT_NEAR(cam.vertical_fov_radians(), 2 * std::atan(12.0 / 50.0), 1e-6);
}

TEST(Camera, ThinLensRaysMeetOnTheFocusPlane) {
    CameraDesc d;
    d.type = CameraType::ThinLens;
    d.position = {0, 0, 600};
    d.fstop = 2;
    d.focal_length_mm = 85;
    d.focus_distance = 500;
    Camera cam(d, 64, 64);
    glm::vec3 meet[2];
    glm::vec2 lens[2] = {{0.1f, 0.2f}, {0.9f, 0.7f}};
    for (int i = 0; i < 2; ++i) {
        CameraRay r = cam.generate({20, 40}, lens[i]);
        float t = (100.0f - r.origin.z) / r.direction.z;  // the plane z = 600 - 500
        meet[i] = r.origin + t * r.direction;
    }
    EXPECT_NEAR(glm::distance(meet[0], meet[1]), 0.0f, 1e-3f);
    // The aperture is focal length / f-number wide.
    CameraRay edge = cam.generate({32, 32}, {1.0f, 0.5f});
    EXPECT_NEAR(glm::length(edge.origin - glm::vec3(0, 0, 600)), 85.0f / 2 / 2, 0.1f);
}

TEST(PixelFilter, OffsetsFollowTheFilterShape) {
    for (PixelFilter f : {PixelFilter::Box, PixelFilter::Gaussian, PixelFilter::BlackmanHarris}) {
        PixelFilterSampler s(f, 1.5f);
        constexpr int kBins = 12, kN = 120000;
        std::vector<double> hist(kBins, 0.0), expected(kBins, 0.0);
        for (int i = 0; i < kN; ++i) {
            float x = s.sample({(i + 0.5f) / kN, 0.5f}).x;
            ASSERT_LE(std::abs(x), 1.5f);
            hist[static_cast<std::size_t>(std::min(kBins - 1, int((x + 1.5f) / 3.0f * kBins)))] +=
                1;
        }
        double total = 0;
        for (int b = 0; b < kBins; ++b) {
            for (int k = 0; k < 100; ++k) {
                float x = -1.5f + 3.0f * (b + (k + 0.5f) / 100) / kBins;
                expected[static_cast<std::size_t>(b)] += PixelFilterSampler::profile(f, x, 1.5f);
            }
            total += expected[static_cast<std::size_t>(b)];
        }
        for (int b = 0; b < kBins; ++b) {
            EXPECT_NEAR(hist[static_cast<std::size_t>(b)] / kN,
                        expected[static_cast<std::size_t>(b)] / total, 0.003)
                << "filter " << static_cast<int>(f) << " bin " << b;
        }
    }
}

}  // namespace
}  // namespace yuz::render
