#include "render/distribution.h"

#include <algorithm>
#include <stdexcept>

namespace yuz::render {

Distribution1D::Distribution1D(std::span<const float> weights)
    : weights_(weights.begin(), weights.end()), cdf_(weights.size() + 1, 0.0f) {
    if (weights_.empty()) throw std::invalid_argument("Distribution1D: no weights");
    double n = static_cast<double>(weights_.size());
    double sum = 0;
    std::vector<double> running(weights_.size() + 1, 0.0);
    for (std::size_t i = 0; i < weights_.size(); ++i) {
        sum += std::max(0.0f, weights_[i]) / n;
        running[i + 1] = sum;
    }
    integral_ = static_cast<float>(sum);
    if (sum <= 0) {
        // All zero: fall back to uniform so sampling stays defined.
        std::fill(weights_.begin(), weights_.end(), 1.0f);
        for (std::size_t i = 0; i <= weights_.size(); ++i) {
            cdf_[i] = static_cast<float>(static_cast<double>(i) / n);
        }
        integral_ = 0;
        return;
    }
    for (std::size_t i = 0; i <= weights_.size(); ++i) {
        cdf_[i] = static_cast<float>(running[i] / sum);
    }
    cdf_.back() = 1.0f;
}

float Distribution1D::sample(float u, float* pdf, int* cell) const {
    // The last cdf entry <= u, skipping empty cells.
    auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    int i = std::clamp(static_cast<int>(it - cdf_.begin()) - 1, 0, size() - 1);
    float lo = cdf_[static_cast<std::size_t>(i)], hi = cdf_[static_cast<std::size_t>(i) + 1];
    float du = hi > lo ? (u - lo) / (hi - lo) : 0.5f;
    float mean = integral_ > 0 ? integral_ : 1.0f;
    if (pdf) *pdf = weights_[static_cast<std::size_t>(i)] / mean;
    if (cell) *cell = i;
    float x = (static_cast<float>(i) + du) / static_cast<float>(size());
    return std::min(x, 0x1.fffffep-1f);
}

float Distribution1D::pdf(float x) const {
    int i = std::clamp(static_cast<int>(x * static_cast<float>(size())), 0, size() - 1);
    float mean = integral_ > 0 ? integral_ : 1.0f;
    return weights_[static_cast<std::size_t>(i)] / mean;
}

Distribution2D::Distribution2D(std::span<const float> weights, int width, int height) {
    std::vector<float> row_integrals;
    for (int y = 0; y < height; ++y) {
        rows_.emplace_back(weights.subspan(static_cast<std::size_t>(y) * width, width));
        row_integrals.push_back(rows_.back().integral());
    }
    marginal_ = Distribution1D(row_integrals);
}

glm::vec2 Distribution2D::sample(glm::vec2 u, float* pdf) const {
    float pdf_y, pdf_x;
    int row;
    float y = marginal_.sample(u.y, &pdf_y, &row);
    float x = rows_[static_cast<std::size_t>(row)].sample(u.x, &pdf_x, nullptr);
    if (pdf) *pdf = pdf_x * pdf_y;
    return {x, y};
}

float Distribution2D::pdf(glm::vec2 p) const {
    int row = std::clamp(static_cast<int>(p.y * static_cast<float>(rows_.size())), 0,
                         static_cast<int>(rows_.size()) - 1);
    return marginal_.pdf(p.y) * rows_[static_cast<std::size_t>(row)].pdf(p.x);
}

}  // namespace yuz::render
