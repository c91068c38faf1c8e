#include "image/preview.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"

namespace yuz {

std::vector<unsigned char> display_pixels_8bit(const FrameBuffer& frame,
                                               const ColorPipeline& color) {
    const std::size_t n = static_cast<std::size_t>(frame.width) * frame.height;
    if (frame.beauty.size() != n * 4)
        throw std::invalid_argument("frame buffer beauty does not match its size");
    std::vector<float> rgb(n * 3);
    color.to_display(frame.beauty.data(), n, rgb.data());
    std::vector<unsigned char> out(n * 3);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = static_cast<unsigned char>(rgb[i] * 255.0f + 0.5f);
    return out;
}

void write_png_preview(const std::filesystem::path& path, const FrameBuffer& frame,
                       const ColorPipeline& color) {
    const auto pixels = display_pixels_8bit(frame, color);
    std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        auto out = OIIO::ImageOutput::create(tmp.string());
        if (!out) throw std::runtime_error("cannot write PNG: " + OIIO::geterror());
        OIIO::ImageSpec spec(frame.width, frame.height, 3, OIIO::TypeUInt8);
        spec.attribute("oiio:ColorSpace", color.display() == "sRGB" ? "sRGB" : color.display());
        spec.attribute("Software", "yuz");
        if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeUInt8, pixels.data()) ||
            !out->close())
            throw std::runtime_error(fmt::format("{}: {}", tmp.string(), out->geterror()));
    });
}

}  // namespace yuz
