#include "render/pixel_filter.h"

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

PixelFilterSampler::PixelFilterSampler(PixelFilter filter, float radius) : radius_(radius) {
    std::vector<float> table(kTableSize);
    for (int i = 0; i < kTableSize; ++i) {
        float x = ((static_cast<float>(i) + 0.5f) / kTableSize * 2.0f - 1.0f) * radius;
        table[static_cast<std::size_t>(i)] = profile(filter, x, radius);
    }
    axis_ = Distribution1D(table);
}

glm::vec2 PixelFilterSampler::sample(glm::vec2 u) const {
    float x = axis_.sample(u.x, nullptr, nullptr);
    float y = axis_.sample(u.y, nullptr, nullptr);
    return {(2.0f * x - 1.0f) * radius_, (2.0f * y - 1.0f) * radius_};
}

}  // namespace yuz::render
