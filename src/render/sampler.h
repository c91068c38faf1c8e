#pragma once
// Low-discrepancy samples that are a pure function of (seed, frame, pixel, sample index,
// dimension): the same image whatever the thread count or tile order. Each pair of dimensions
// is the 2D Sobol (0,2)-sequence, Owen-scrambled (Burley 2020, "Practical Hash-based Owen
// Scrambling") and index-shuffled per pixel and dimension, the "padded" construction of
// pbrt-v4 that keeps every 2D projection well stratified.
//
// The sampler runs a few times per path vertex, so it is defined here to be inlined into the
// integrator; skip() advances past dimensions a path does not need (a pinhole camera's lens,
// a material's single lobe) without computing them, so every later dimension keeps its value.

#include <algorithm>
#include <cstdint>

#include <glm/vec2.hpp>

#include "core/hash.h"

namespace yuz::render {

namespace sampler_detail {

// Bit reversal: a byte swap, then the bits within each byte.
inline std::uint32_t reverse_bits(std::uint32_t x) {
    x = __builtin_bswap32(x);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    return ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
}

// The hash at the heart of Owen scrambling, applied to bit-reversed values: each bit is
// flipped by a function of the bits below it, i.e. of the more significant bits of the
// unreversed value (Laine-Karras hash, Vegdahl's constants).
inline std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

// The second Sobol dimension's generator matrix applied a byte at a time: entry [b][v] is the
// xor of the direction numbers of the set bits of v placed at byte b, stored bit-reversed when
// `reversed` (reversal is linear over xor, so a reversed table gives the reversed point).
// Direction numbers (primitive polynomial x + 1): v_k = v_{k-1} ^ (v_{k-1} >> 1), from 1/2.
struct SobolDim1Tables {
    std::uint32_t entry[4][256];
    constexpr explicit SobolDim1Tables(bool reversed) : entry{} {
        std::uint32_t directions[32] = {};
        std::uint32_t v = 0x80000000u;
        for (int k = 0; k < 32; ++k, v ^= v >> 1) {
            std::uint32_t r = 0;
            for (int bit = 0; bit < 32; ++bit) {
                if (v & (1u << bit)) r |= 1u << (31 - bit);
            }
            directions[k] = reversed ? r : v;
        }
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
    std::uint32_t operator()(std::uint32_t i) const {
        return entry[0][i & 0xffu] ^ entry[1][(i >> 8) & 0xffu] ^ entry[2][(i >> 16) & 0xffu] ^
               entry[3][i >> 24];
    }
};
inline constexpr SobolDim1Tables kSobolDim1{false};
inline constexpr SobolDim1Tables kSobolDim1Reversed{true};

// The largest float below 1, so a scrambled 0xffffffff never rounds up to 1.
inline float to_unit(std::uint32_t bits) {
    return std::min(static_cast<float>(bits) * 0x1p-32f, 0x1.fffffep-1f);
}

}  // namespace sampler_detail

// Nested uniform (Owen) scramble of the bits of x, seeded.
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    using namespace sampler_detail;
    return reverse_bits(laine_karras(reverse_bits(x), seed));
}

// The first two Sobol dimensions of index i, as 32-bit fixed-point fractions.
inline std::uint32_t sobol_dim0(std::uint32_t i) {
    return sampler_detail::reverse_bits(i);
}
inline std::uint32_t sobol_dim1(std::uint32_t i) {
    return sampler_detail::kSobolDim1(i);
}

class PixelSampler {
  public:
    // What the samples of one pixel share; hash it once per pixel, not once per sample.
    static std::uint64_t pixel_hash(std::uint64_t seed, int frame, int x, int y) {
        return hash_values(seed, static_cast<std::uint32_t>(frame), static_cast<std::uint32_t>(x),
                           static_cast<std::uint32_t>(y));
    }

    PixelSampler() : PixelSampler(std::uint64_t{0}, 0) {}  // a placeholder, to be assigned
    PixelSampler(std::uint64_t seed, int frame, int x, int y, std::uint32_t sample_index)
        : PixelSampler(pixel_hash(seed, frame, x, y), sample_index) {}
    PixelSampler(std::uint64_t pixel_hash, std::uint32_t sample_index)
        : pixel_hash_(pixel_hash), reversed_index_(sampler_detail::reverse_bits(sample_index)) {}

    // owen_scramble(sobol(owen_scramble(index, a)), b), with the sample index reversed once per
    // sample and dimension 0 of Sobol (itself a bit reversal) cancelling a reversal of the
    // scramble.
    float get_1d() {
        using namespace sampler_detail;
        Seeds s = seeds_for(dimension_++);
        std::uint32_t shuffled = reverse_bits(laine_karras(reversed_index_, s.shuffle));
        return to_unit(reverse_bits(laine_karras(shuffled, s.x)));
    }
    glm::vec2 get_2d() {
        using namespace sampler_detail;
        Seeds s = seeds_for(dimension_);
        dimension_ += 2;
        std::uint32_t shuffled = reverse_bits(laine_karras(reversed_index_, s.shuffle));
        return {to_unit(reverse_bits(laine_karras(shuffled, s.x))),
                to_unit(reverse_bits(laine_karras(kSobolDim1Reversed(shuffled), s.y)))};
    }
    // Dimensions this sample does not use, passed over so later ones are unchanged.
    void skip(int dimensions) { dimension_ += dimensions; }
    // The next dimension(s) if `used`, else skipped (giving 0): a path that does not need them
    // costs no hashing and leaves later dimensions where they were.
    float get_1d_if(bool used) {
        if (used) return get_1d();
        skip(1);
        return 0.0f;
    }
    glm::vec2 get_2d_if(bool used) {
        if (used) return get_2d();
        skip(2);
        return glm::vec2(0.0f);
    }
    int dimension() const { return dimension_; }

  private:
    // Three independent 32-bit seeds for one dimension (index shuffle, x and y scrambles).
    struct Seeds {
        std::uint32_t shuffle, x, y;
    };
    Seeds seeds_for(int dimension) const {
        std::uint64_t h =
            mix64(pixel_hash_ + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(dimension + 1));
        auto lo = static_cast<std::uint32_t>(h), hi = static_cast<std::uint32_t>(h >> 32);
        return {lo, hi, (lo * 0x9e3779b9u) ^ (hi >> 7) ^ 0x632be5abu};
    }
    std::uint64_t pixel_hash_;
    std::uint32_t reversed_index_;  // the sample index, bit-reversed once for every dimension
    int dimension_ = 0;
};

}  // namespace yuz::render
