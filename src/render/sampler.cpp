#include "render/sampler.h"

#include <algorithm>
#include <cmath>

#include "core/hash.h"

namespace yuz::render {
namespace {

std::uint32_t reverse_bits(std::uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// The largest float below 1, so a scrambled 0xffffffff never rounds up to 1.
constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

float to_unit(std::uint32_t bits) {
    return std::min(static_cast<float>(bits) * 0x1p-32f, kOneMinusEpsilon);
}

}  // namespace

std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    x = reverse_bits(x);
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return reverse_bits(x);
}

std::uint32_t sobol_dim0(std::uint32_t i) {
    return reverse_bits(i);
}

std::uint32_t sobol_dim1(std::uint32_t i) {
    // Direction numbers of the second dimension (primitive polynomial x + 1): v_k =
    // v_{k-1} ^ (v_{k-1} >> 1), starting from 1/2.
    std::uint32_t result = 0;
    std::uint32_t v = 0x80000000u;
    for (; i != 0; i >>= 1, v ^= v >> 1) {
        if (i & 1u) result ^= v;
    }
    return result;
}

PixelSampler::PixelSampler(std::uint64_t seed, int frame, int x, int y, std::uint32_t sample_index)
    : pixel_hash_(hash_values(seed, static_cast<std::uint32_t>(frame),
                              static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y))),
      index_(sample_index) {}

std::uint32_t PixelSampler::hash_for(int dimension, std::uint32_t salt) const {
    return static_cast<std::uint32_t>(
        hash_values(pixel_hash_, static_cast<std::uint32_t>(dimension), salt) >> 32);
}

float PixelSampler::get_1d() {
    int d = dimension_++;
    std::uint32_t i = owen_scramble(index_, hash_for(d, 0));
    return to_unit(owen_scramble(sobol_dim0(i), hash_for(d, 1)));
}

glm::vec2 PixelSampler::get_2d() {
    int d = dimension_;
    dimension_ += 2;
    std::uint32_t i = owen_scramble(index_, hash_for(d, 0));
    return {to_unit(owen_scramble(sobol_dim0(i), hash_for(d, 1))),
            to_unit(owen_scramble(sobol_dim1(i), hash_for(d, 2)))};
}

}  // namespace yuz::render
