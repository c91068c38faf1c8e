#include "image/exr_parts.h"

#include <fmt/core.h>

#include <stdexcept>

#include "image/cryptomatte.h"

namespace yuz {

namespace {

std::size_t pixel_count(const FrameBuffer& f) {
    return static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height);
}

void check_size(const std::string& what, std::size_t got, std::size_t want) {
    if (got != want)
        throw std::invalid_argument(
            fmt::format("frame buffer {}: {} values, expected {}", what, got, want));
}

ExrPart beauty_part(const FrameBuffer& f, bool with_pixels) {
    ExrPart part{"rgba", {"R", "G", "B", "A"}, std::vector<bool>(4, false), true, 3, {}};
    if (with_pixels) {
        check_size("beauty", f.beauty.size(), pixel_count(f) * 4);
        part.pixels = f.beauty;
    }
    return part;
}

ExrPart aov_part(const FrameBuffer& f, const AovLayer& layer, bool with_pixels) {
    ExrPart part;
    part.name = layer.name;
    for (const auto& c : layer.channels)
        part.channels.push_back(
            layer.channels.size() == 1 && c == layer.name ? c : layer.name + "." + c);
    // Data (normals, positions, depth) is measured, not looked at: half float would quantize a
    // position 600 mm away to 0.25 mm steps, so data layers are always 32-bit float.
    part.full_float.assign(part.channels.size(), layer.is_data);
    if (with_pixels) {
        check_size("AOV " + layer.name, layer.pixels.size(),
                   pixel_count(f) * layer.channels.size());
        part.pixels = layer.pixels;
    }
    return part;
}

ExrPart cryptomatte_part(const FrameBuffer& f, const CryptomatteLayer& layer, bool with_pixels) {
    ExrPart part;
    part.name = layer.name;
    const auto layers = cryptomatte_channel_layers(layer.name, layer.ranks);
    for (const auto& l : layers)
        for (const char* c : {".R", ".G", ".B", ".A"}) part.channels.push_back(l + c);
    part.full_float.assign(part.channels.size(), true);
    if (!with_pixels) return part;

    const std::size_t n = pixel_count(f), ranks = static_cast<std::size_t>(layer.ranks);
    check_size("Cryptomatte " + layer.name + " ids", layer.ids.size(), n * ranks);
    check_size("Cryptomatte " + layer.name + " coverage", layer.coverage.size(), n * ranks);
    const std::size_t nc = part.channels.size();
    // An odd rank count leaves the last layer's B/A as an empty rank: id 0, coverage 0.
    part.pixels.assign(n * nc, 0.0f);
    for (std::size_t p = 0; p < n; ++p)
        for (std::size_t r = 0; r < ranks; ++r) {
            const std::uint32_t id = layer.ids[p * ranks + r];
            const float coverage = layer.coverage[p * ranks + r];
            part.pixels[p * nc + 2 * r] = coverage > 0 ? cryptomatte_id_to_float(id) : 0.0f;
            part.pixels[p * nc + 2 * r + 1] = coverage;
        }
    return part;
}

}  // namespace

std::vector<ExrPart> split_into_parts(const FrameBuffer& frame, bool with_pixels) {
    std::vector<ExrPart> parts;
    parts.push_back(beauty_part(frame, with_pixels));
    for (const auto& aov : frame.aovs) parts.push_back(aov_part(frame, aov, with_pixels));
    for (const auto& crypto : frame.cryptomattes)
        parts.push_back(cryptomatte_part(frame, crypto, with_pixels));
    return parts;
}

ExrPart merge_parts(std::vector<ExrPart> parts, int width, int height) {
    if (parts.size() == 1) return std::move(parts.front());
    ExrPart merged{"rgba", {}, {}, false, parts.front().alpha_channel, {}};
    for (const auto& p : parts) {
        merged.channels.insert(merged.channels.end(), p.channels.begin(), p.channels.end());
        merged.full_float.insert(merged.full_float.end(), p.full_float.begin(), p.full_float.end());
    }
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (parts.front().pixels.empty()) return merged;
    const std::size_t nc = merged.channels.size();
    merged.pixels.resize(n * nc);
    std::size_t first = 0;
    for (const auto& p : parts) {
        const std::size_t pc = p.channels.size();
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < pc; ++c)
                merged.pixels[i * nc + first + c] = p.pixels[i * pc + c];
        first += pc;
    }
    return merged;
}

MergedRows::MergedRows(const FrameBuffer& frame)
    : part_(merge_parts(split_into_parts(frame, false), frame.width, frame.height)),
      width_(static_cast<std::size_t>(frame.width)) {
    const std::size_t n = pixel_count(frame);
    check_size("beauty", frame.beauty.size(), n * 4);
    sources_.push_back({frame.beauty.data(), 4});
    for (const auto& aov : frame.aovs) {
        check_size("AOV " + aov.name, aov.pixels.size(), n * aov.channels.size());
        sources_.push_back({aov.pixels.data(), aov.channels.size()});
    }
    crypto_parts_.reserve(frame.cryptomattes.size());
    for (const auto& crypto : frame.cryptomattes) {
        crypto_parts_.push_back(cryptomatte_part(frame, crypto, true));
        sources_.push_back(
            {crypto_parts_.back().pixels.data(), crypto_parts_.back().channels.size()});
    }
}

void MergedRows::fill(int y0, int y1, float* out) const {
    const std::size_t nc = part_.channels.size();
    const std::size_t begin = static_cast<std::size_t>(y0) * width_,
                      end = static_cast<std::size_t>(y1) * width_;
    std::size_t first = 0;
    for (const Source& src : sources_) {
        for (std::size_t i = begin; i < end; ++i)
            for (std::size_t c = 0; c < src.channels; ++c)
                out[(i - begin) * nc + first + c] = src.pixels[i * src.channels + c];
        first += src.channels;
    }
}

}  // namespace yuz
