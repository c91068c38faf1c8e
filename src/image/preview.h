#pragma once
// An 8-bit PNG of a frame as the display shows it: the graded image through the pipeline's
// display and view (sRGB by default). Written atomically.

#include <filesystem>

#include "core/frame_buffer.h"
#include "image/color_pipeline.h"

namespace yuz {

void write_png_preview(const std::filesystem::path& path, const FrameBuffer& frame,
                       const ColorPipeline& color);

// The display-encoded 8-bit RGB of the frame, row-major from the top-left (what the PNG holds).
std::vector<unsigned char> display_pixels_8bit(const FrameBuffer& frame,
                                               const ColorPipeline& color);

}  // namespace yuz
