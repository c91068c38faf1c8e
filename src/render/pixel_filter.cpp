#include "render/pixel_filter.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/sampling.h"

namespace yuz::render {
namespace {
constexpr int kTableSize = 256;
}

float PixelFilterSampler::profile(PixelFilter filter, float x, float radius) {
    if (std::abs(x) > radius) return 0;
    switch (filter) {
        case PixelFilter::Box:
            return 1;
        case PixelFilter::Gaussian: {
            // Standard deviation radius / 3, shifted to reach zero at the radius.
            float sigma = radius / 3.0f;
            auto g = [&](float t) { return std::exp(-t * t / (2 * sigma * sigma)); };
            return std::max(0.0f, g(x) - g(radius));
        }
        case PixelFilter::BlackmanHarris: {
            float t = 0.5f * (x / radius + 1.0f);  // 0..1 across the support
            constexpr float a0 = 0.35875f, a1 = 0.48829f, a2 = 0.14128f, a3 = 0.01168f;
            return a0 - a1 * std::cos(2 * kPi * t) + a2 * std::cos(4 * kPi * t) -
                   a3 * std::cos(6 * kPi * t);
        }
    }
    return 0;
}

PixelFilterSampler::PixelFilterSampler(PixelFilter filter, float radius)
    : radius_(radius), box_(filter == PixelFilter::Box) {
    std::vector<float> table(kTableSize);
    for (int i = 0; i < kTableSize; ++i) {
        float x = ((static_cast<float>(i) + 0.5f) / kTableSize * 2.0f - 1.0f) * radius;
        table[static_cast<std::size_t>(i)] = profile(filter, x, radius);
    }
    Distribution1D axis(table);
    constexpr int kInverseSize = 1024;
    inverse_cdf_.resize(kInverseSize + 1);
    for (int k = 0; k <= kInverseSize; ++k) {
        float u = std::min(static_cast<float>(k) / kInverseSize, 0x1.fffffep-1f);
        inverse_cdf_[static_cast<std::size_t>(k)] = axis.sample(u, nullptr, nullptr);
    }
    inverse_cdf_.back() = 1.0f;
}

float PixelFilterSampler::warp(float u) const {
    if (box_) return u;
    float x = u * static_cast<float>(inverse_cdf_.size() - 1);
    auto i = static_cast<std::size_t>(x);
    if (i + 1 >= inverse_cdf_.size()) return inverse_cdf_.back();
    float f = x - static_cast<float>(i);
    return inverse_cdf_[i] + f * (inverse_cdf_[i + 1] - inverse_cdf_[i]);
}

glm::vec2 PixelFilterSampler::sample(glm::vec2 u) const {
    return {(2.0f * warp(u.x) - 1.0f) * radius_, (2.0f * warp(u.y) - 1.0f) * radius_};
}

}  // namespace yuz::render
