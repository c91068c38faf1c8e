#pragma once
// Pixel filters by importance sampling (filter importance sampling, Ernst et al. 2006): each
// camera sample lands at an offset drawn from the filter's own shape, so every sample weighs
// the same and touches one pixel only, which keeps pixels independent and the image the same
// whatever the tile order. The filters are separable; each axis is tabulated.

#include <vector>

#include <glm/vec2.hpp>

#include "render/distribution.h"
#include "scene/scene_desc.h"

namespace yuz::render {

class PixelFilterSampler {
  public:
    PixelFilterSampler(PixelFilter filter, float radius);
    // An offset from the pixel centre, in pixels.
    glm::vec2 sample(glm::vec2 u) const;
    float radius() const { return radius_; }
    // The filter's 1D profile at x in [-radius, radius] (for tests).
    static float profile(PixelFilter filter, float x, float radius);

  private:
    float radius_;
    bool box_;
    // The inverse of the tabulated profile's CDF at evenly spaced probabilities: a sample is
    // one lookup and a lerp instead of a search.
    std::vector<float> inverse_cdf_;
    float warp(float u) const;
};

}  // namespace yuz::render
