#pragma once
// Low-discrepancy samples that are a pure function of (seed, frame, pixel, sample index,
// dimension): the same image whatever the thread count or tile order. Each pair of dimensions
// is the 2D Sobol (0,2)-sequence, Owen-scrambled (Burley 2020, "Practical Hash-based Owen
// Scrambling") and index-shuffled per pixel and dimension, the "padded" construction of
// pbrt-v4 that keeps every 2D projection well stratified.

#include <cstdint>

#include <glm/vec2.hpp>

namespace yuz::render {

// Nested uniform (Owen) scramble of the bits of x, seeded (Laine-Karras hash, Vegdahl's
// constants).
std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed);

// The first two Sobol dimensions of index i, as 32-bit fixed-point fractions.
std::uint32_t sobol_dim0(std::uint32_t i);
std::uint32_t sobol_dim1(std::uint32_t i);

class PixelSampler {
  public:
    PixelSampler(std::uint64_t seed, int frame, int x, int y, std::uint32_t sample_index);

    float get_1d();
    glm::vec2 get_2d();
    int dimension() const { return dimension_; }

  private:
    // Three independent 32-bit seeds for one dimension (index shuffle, x and y scrambles).
    struct Seeds {
        std::uint32_t shuffle, x, y;
    };
    Seeds seeds_for(int dimension) const;
    std::uint64_t pixel_hash_;
    std::uint32_t reversed_index_;  // the sample index, bit-reversed once for every dimension
    int dimension_ = 0;
};

}  // namespace yuz::render
