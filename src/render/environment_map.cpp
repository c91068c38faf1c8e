#include "render/lights.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <cmath>

#include "core/error.h"

namespace yuz::render {

EnvironmentMap::EnvironmentMap(std::vector<float> rgb, int width, int height,
                               float rotation_radians)
    : rgb_(std::move(rgb)), width_(width), height_(height), rotation_(rotation_radians) {
    // Sample texels by luminance times their solid angle (sin theta of the row centre).
    std::vector<float> weights(static_cast<std::size_t>(width_) * height_);
    for (int y = 0; y < height_; ++y) {
        float sin_theta = std::sin(kPi * (static_cast<float>(y) + 0.5f) / height_);
        for (int x = 0; x < width_; ++x) {
            std::size_t i = static_cast<std::size_t>(y) * width_ + x;
            Color c(rgb_[3 * i], rgb_[3 * i + 1], rgb_[3 * i + 2]);
            weights[i] = std::max(0.0f, luminance(c)) * sin_theta;
        }
    }
    distribution_ = Distribution2D(weights, width_, height_);
}

EnvironmentMap EnvironmentMap::load(const std::filesystem::path& file, float rotation_radians) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) {
        throw InputError(
            fmt::format("{}: cannot read environment image: {}", file.string(), OIIO::geterror()));
    }
    const OIIO::ImageSpec& spec = in->spec();
    int w = spec.width, h = spec.height, channels = spec.nchannels;
    std::vector<float> pixels(static_cast<std::size_t>(w) * h * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
        throw InputError(
            fmt::format("{}: cannot read environment image: {}", file.string(), in->geterror()));
    }
    std::vector<float> rgb(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) {
        for (int c = 0; c < 3; ++c) {
            // Grey images repeat their one channel.
            rgb[3 * i + c] = pixels[i * channels + std::min(c, channels - 1)];
        }
    }
    return EnvironmentMap(std::move(rgb), w, h, rotation_radians);
}

glm::vec2 EnvironmentMap::to_uv(const glm::vec3& dir) const {
    float phi = std::atan2(dir.x, -dir.z) - rotation_;
    float u = phi / (2.0f * kPi) + 0.5f;
    u -= std::floor(u);
    float v = std::acos(std::clamp(dir.y, -1.0f, 1.0f)) / kPi;
    return {u, v};
}

glm::vec3 EnvironmentMap::from_uv(glm::vec2 uv) const {
    float phi = (uv.x - 0.5f) * 2.0f * kPi + rotation_;
    float theta = uv.y * kPi;
    float s = std::sin(theta);
    return {s * std::sin(phi), std::cos(theta), -s * std::cos(phi)};
}

Color EnvironmentMap::eval(const glm::vec3& dir) const {
    glm::vec2 uv = to_uv(dir);
    int x = std::min(static_cast<int>(uv.x * width_), width_ - 1);
    int y = std::min(static_cast<int>(uv.y * height_), height_ - 1);
    std::size_t i = static_cast<std::size_t>(y) * width_ + x;
    return {rgb_[3 * i], rgb_[3 * i + 1], rgb_[3 * i + 2]};
}

glm::vec3 EnvironmentMap::sample(glm::vec2 u, float* pdf) const {
    float pdf_uv;
    glm::vec2 uv = distribution_.sample(u, &pdf_uv);
    float sin_theta = std::sin(uv.y * kPi);
    *pdf = sin_theta > 0 ? pdf_uv / (2.0f * kPi * kPi * sin_theta) : 0.0f;
    return from_uv(uv);
}

float EnvironmentMap::pdf(const glm::vec3& dir) const {
    glm::vec2 uv = to_uv(dir);
    float sin_theta = std::sin(uv.y * kPi);
    return sin_theta > 0 ? distribution_.pdf(uv) / (2.0f * kPi * kPi * sin_theta) : 0.0f;
}

}  // namespace yuz::render
