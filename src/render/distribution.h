#pragma once
// Piecewise-constant distributions for importance sampling: 1D (filters, rows of an image)
// and 2D (an environment image: a marginal over rows, a conditional per row).

#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace yuz::render {

class Distribution1D {
  public:
    Distribution1D() = default;
    explicit Distribution1D(std::span<const float> weights);  // weights >= 0, not all zero

    // A continuous sample in [0, 1): density pdf (relative to length 1), cell index.
    float sample(float u, float* pdf, int* cell) const;
    float pdf(float x) const;  // x in [0, 1)
    float integral() const { return integral_; }
    int size() const { return static_cast<int>(weights_.size()); }
    float weight(int i) const { return weights_[static_cast<std::size_t>(i)]; }

  private:
    std::vector<float> weights_;
    std::vector<float> cdf_;  // size + 1
    float integral_ = 0;      // mean weight
};

class Distribution2D {
  public:
    Distribution2D() = default;
    // weights row-major, height rows of width; sample returns (x, y) in [0, 1)^2.
    Distribution2D(std::span<const float> weights, int width, int height);

    glm::vec2 sample(glm::vec2 u, float* pdf) const;
    float pdf(glm::vec2 p) const;

  private:
    std::vector<Distribution1D> rows_;
    Distribution1D marginal_;
};

}  // namespace yuz::render
