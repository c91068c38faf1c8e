#pragma once
// Cryptomatte 1.1 encoding: how a MurmurHash3 id becomes a float pixel value, the metadata key
// of a layer and its manifest (name -> id as 8 hex digits of the float's bits).

#include <cstdint>
#include <string>
#include <vector>

namespace yuz {

// The id with its exponent clamped to [1, 254], so its float is never denormal, inf or NaN
// (the specification's rule). Idempotent.
std::uint32_t cryptomatte_float_bits(std::uint32_t id);
float cryptomatte_id_to_float(std::uint32_t id);

// The 7-hex-digit key of `cryptomatte/<key>/...` metadata: the first 7 hex digits of the
// MurmurHash3 of the layer name, the same in every frame and shot.
std::string cryptomatte_key(const std::string& layer_name);

// {"name": "xxxxxxxx", ...}: the ids as they appear in the pixels, names sorted.
std::string cryptomatte_manifest(const std::vector<std::string>& names);

// "CryptoObject00", "CryptoObject01", ...: one RGBA layer per two ranks.
std::vector<std::string> cryptomatte_channel_layers(const std::string& layer_name, int ranks);

}  // namespace yuz
