#include "image/cryptomatte.h"

#include <fmt/core.h>

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/hash.h"

namespace yuz {

std::uint32_t cryptomatte_float_bits(std::uint32_t id) {
    const std::uint32_t exponent = std::clamp<std::uint32_t>((id >> 23) & 0xffu, 1u, 254u);
    return (id & 0x807fffffu) | (exponent << 23);
}

float cryptomatte_id_to_float(std::uint32_t id) {
    const std::uint32_t bits = cryptomatte_float_bits(id);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

std::string cryptomatte_key(const std::string& layer_name) {
    return fmt::format("{:08x}", murmur3_32(layer_name)).substr(0, 7);
}

std::string cryptomatte_manifest(const std::vector<std::string>& names) {
    nlohmann::json manifest = nlohmann::json::object();  // keys come out sorted
    for (const auto& name : names)
        manifest[name] = fmt::format("{:08x}", cryptomatte_float_bits(murmur3_32(name)));
    return manifest.dump();
}

std::vector<std::string> cryptomatte_channel_layers(const std::string& layer_name, int ranks) {
    std::vector<std::string> layers;
    for (int i = 0; i * 2 < ranks; ++i) layers.push_back(fmt::format("{}{:02d}", layer_name, i));
    return layers;
}

}  // namespace yuz
