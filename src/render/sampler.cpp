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

// The hash at the heart of Owen scrambling, applied to bit-reversed values: each bit is
// flipped by a function of the bits below it, i.e. of the more significant bits of the
// unreversed value.
inline std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

}  // namespace

std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    return reverse_bits(laine_karras(reverse_bits(x), seed));
}

std::uint32_t sobol_dim0(std::uint32_t i) {
    return reverse_bits(i);
}

namespace {

// The second dimension's generator matrix applied a byte at a time: entry [b][v] is the xor of
// the direction numbers of the set bits of v placed at byte b. Direction numbers (primitive
// polynomial x + 1): v_k = v_{k-1} ^ (v_{k-1} >> 1), starting from 1/2.
struct SobolDim1Tables {
    std::uint32_t entry[4][256];
    constexpr SobolDim1Tables() : entry{} {
        std::uint32_t directions[32] = {};
        std::uint32_t v = 0x80000000u;
        for (int k = 0; k < 32; ++k, v ^= v >> 1) directions[k] = v;
        for (int b = 0; b < 4; ++b) {
            for (int value = 0; value < 256; ++value) {
                std::uint32_t x = 0;
                for (int bit = 0; bit < 8; ++bit) {
                    if (value & (1 << bit)) x ^= directions[8 * b + bit];
                }
                entry[b][value] = x;
            }
        }
    }
};
constexpr SobolDim1Tables kSobolDim1;

}  // namespace

std::uint32_t sobol_dim1(std::uint32_t i) {
    return kSobolDim1.entry[0][i & 0xffu] ^ kSobolDim1.entry[1][(i >> 8) & 0xffu] ^
           kSobolDim1.entry[2][(i >> 16) & 0xffu] ^ kSobolDim1.entry[3][i >> 24];
}

PixelSampler::PixelSampler(std::uint64_t seed, int frame, int x, int y, std::uint32_t sample_index)
    : pixel_hash_(hash_values(seed, static_cast<std::uint32_t>(frame),
                              static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y))),
      reversed_index_(reverse_bits(sample_index)) {}

PixelSampler::Seeds PixelSampler::seeds_for(int dimension) const {
    std::uint64_t h =
        mix64(pixel_hash_ + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(dimension + 1));
    auto lo = static_cast<std::uint32_t>(h), hi = static_cast<std::uint32_t>(h >> 32);
    return {lo, hi, (lo * 0x9e3779b9u) ^ (hi >> 7) ^ 0x632be5abu};
}

// owen_scramble(sobol(owen_scramble(index, a)), b), with the sample index reversed once per
// sample and dimension 0 of Sobol (itself a bit reversal) cancelling a reversal of the scramble.
float PixelSampler::get_1d() {
    Seeds s = seeds_for(dimension_++);
    std::uint32_t shuffled = reverse_bits(laine_karras(reversed_index_, s.shuffle));
    return to_unit(reverse_bits(laine_karras(shuffled, s.x)));
}

glm::vec2 PixelSampler::get_2d() {
    Seeds s = seeds_for(dimension_);
    dimension_ += 2;
    std::uint32_t shuffled = reverse_bits(laine_karras(reversed_index_, s.shuffle));
    return {to_unit(reverse_bits(laine_karras(shuffled, s.x))),
            to_unit(owen_scramble(sobol_dim1(shuffled), s.y))};
}

}  // namespace yuz::render
