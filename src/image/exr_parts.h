#pragma once
// How a FrameBuffer splits into EXR parts: which channels, which pixel types, whether lossy
// compression may touch them. Internal to the image module.

#include <string>
#include <vector>

#include "core/frame_buffer.h"
#include "scene/scene_desc.h"

namespace yuz {

struct ExrPart {
    std::string name;  // the part name ("rgba", "albedo", "CryptoObject")
    std::vector<std::string> channels;
    std::vector<bool> full_float;  // per channel: must be 32-bit float (Cryptomatte ids)
    bool beauty_only = false;      // only R G B A: lossy DWA compression allowed
    int alpha_channel = -1;
    std::vector<float> pixels;  // interleaved, width * height * channels.size()
};

// One part per layer kind (beauty, each AOV, each Cryptomatte); with `with_pixels` false only
// names and types are filled in.
std::vector<ExrPart> split_into_parts(const FrameBuffer& frame, bool with_pixels);

// All parts merged into one, for single-part files.
ExrPart merge_parts(std::vector<ExrPart> parts, int width, int height);

// A frame's layers interleaved into the channels of one part (what merge_parts makes of
// split_into_parts(frame, true)), a band of rows at a time: a 640x480 frame of every layer is
// about 50 MB, and copying it into parts and again into one took longer than rendering it at
// 1 spp. Keeps references into `frame`, which must outlive it.
class MergedRows {
  public:
    explicit MergedRows(const FrameBuffer& frame);
    // Names and types of the merged part, without pixels.
    const ExrPart& part() const { return part_; }
    // Rows [y0, y1), interleaved: (y1 - y0) * width * part().channels.size() floats.
    void fill(int y0, int y1, float* out) const;

  private:
    struct Source {
        const float* pixels;
        std::size_t channels;
    };
    ExrPart part_;
    std::size_t width_ = 0;
    std::vector<Source> sources_;
    std::vector<ExrPart> crypto_parts_;  // Cryptomatte ids as floats, made for the purpose
};

}  // namespace yuz
