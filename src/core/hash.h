#pragma once
// Hashes used for seeding and for IDs. Pure functions of their inputs: a sample's random numbers
// depend on (frame, pixel, sample index) only, never on the thread that computes it.

#include <cstdint>
#include <string_view>

namespace yuz {

// MurmurHash3 x86 32-bit (Appleby), as the Cryptomatte specification requires for names.
std::uint32_t murmur3_32(std::string_view data, std::uint32_t seed = 0);

// A strong 64-bit mix (splitmix64 finaliser).
constexpr std::uint64_t mix64(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

constexpr std::uint64_t hash_combine(std::uint64_t a, std::uint64_t b) {
    return mix64(a ^ (b + 0x9e3779b97f4a7c15ull + (a << 6) + (a >> 2)));
}

template <typename... T>
constexpr std::uint64_t hash_values(std::uint64_t first, T... rest) {
    std::uint64_t h = mix64(first);
    ((h = hash_combine(h, static_cast<std::uint64_t>(rest))), ...);
    return h;
}

}  // namespace yuz
