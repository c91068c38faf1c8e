#pragma once
// Small frame buffers built by hand for the image tests (the renderer is not involved).

#include <filesystem>
#include <string>

#include "core/frame_buffer.h"
#include "core/hash.h"

namespace yuz::test {

inline std::filesystem::path output_dir(const std::string& name) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "image" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Every value differs from its neighbours so a swapped channel or pixel shows.
inline FrameBuffer make_frame(int width = 5, int height = 3, int frame = 7) {
    FrameBuffer f;
    f.width = width;
    f.height = height;
    f.frame = frame;
    const std::size_t n = static_cast<std::size_t>(width) * height;
    for (std::size_t i = 0; i < n; ++i) {
        const float a = i % 4 == 0 ? 0.5f : 1.0f;
        f.beauty.insert(f.beauty.end(), {0.1f * i * a, 0.37f * a, (2.0f + i) * a, a});
    }
    AovLayer albedo{"albedo", {"R", "G", "B"}, false, {}};
    AovLayer normal{"N", {"X", "Y", "Z"}, true, {}};
    AovLayer position{"P", {"X", "Y", "Z"}, true, {}};
    AovLayer depth{"Z", {"Z"}, true, {}};
    AovLayer diffuse{"diffuse_skin", {"R", "G", "B"}, false, {}};
    for (std::size_t i = 0; i < n; ++i) {
        albedo.pixels.insert(albedo.pixels.end(), {0.8f, 0.5f, 0.01f * i});
        normal.pixels.insert(normal.pixels.end(), {0.0f, 0.6f, -0.8f});
        position.pixels.insert(position.pixels.end(), {12.5f * i, -40.25f, 601.75f});
        depth.pixels.push_back(500.0f + i);
        diffuse.pixels.insert(diffuse.pixels.end(), {0.2f, 0.1f * i, 0.05f});
    }
    f.aovs = {albedo, normal, position, depth, diffuse};

    CryptomatteLayer crypto;
    crypto.name = "CryptoObject";
    crypto.names = {"face", "lips", "teeth"};
    crypto.ranks = 3;  // odd on purpose: the last layer's second half is an empty rank
    for (std::size_t i = 0; i < n; ++i) {
        const std::string first = crypto.names[i % 3], second = crypto.names[(i + 1) % 3];
        crypto.ids.insert(crypto.ids.end(), {murmur3_32(first), murmur3_32(second), 0u});
        crypto.coverage.insert(crypto.coverage.end(), {0.75f, 0.25f, 0.0f});
    }
    f.cryptomattes = {crypto};
    f.number_attributes = {{"spp", 64}, {"render_seconds", 12.5}};
    f.string_attributes = {{"head", "default"}};
    f.world_to_camera = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -600, 0, 0, 0, 1};
    f.world_to_ndc = {2, 0, 0.5f, 0, 0, 3, 0.5f, 0, 0, 0, 1, -600, 0, 0, 1, 0};
    f.bad_samples = 3;
    return f;
}

}  // namespace yuz::test
