#pragma once
// Writing a FrameBuffer as an OpenEXR file for compositing. Channel names are what Nuke and
// other compositors expect: R G B A, "<layer>.<channel>" for AOVs (a one-channel layer named
// like its channel, e.g. Z, stays bare), and Cryptomatte 1.1 layers "<name>00".."<name>NN"
// with their cryptomatte/<key>/... metadata. Colour and data layers are half by default (float
// on request); Cryptomatte is always 32-bit float. DWAA/DWAB are lossy and only ever touch the
// beauty: other channels go to a losslessly compressed part, or a single-part file falls back to
// ZIP. Files are written atomically.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/frame_buffer.h"
#include "image/color_pipeline.h"
#include "scene/scene_desc.h"

namespace yuz {

// Facts about the clip that the frame buffer does not carry.
struct ExrFrameInfo {
    int fps = 25;
    std::string working_space = "ACEScg";          // also the graded file's space
    std::optional<Chromaticities> chromaticities;  // of the working space, if known
    std::string scene_hash;                        // of the scene file, hex
    std::string version;                           // yuz version
    bool graded = false;                           // the pixels carry the look/CDL/grade
};

struct ExrWriteResult {
    std::vector<std::string> notes;  // decisions a user should hear about (compression fallback)
};

// The channel names written for a frame laid out like `layout` (its pixels are not read), in
// the order the parts list them. The scheduler uses this to say what a complete frame holds.
std::vector<std::string> exr_channel_names(const FrameBuffer& layout);

// Writes `frame` to `path` (folders created). Throws InputError for an unknown compression,
// std::invalid_argument for a frame buffer whose sizes disagree, std::runtime_error when
// OpenImageIO fails; nothing is left under `path` or a temporary name on failure.
ExrWriteResult write_exr_frame(const std::filesystem::path& path, const FrameBuffer& frame,
                               const OutputDesc& output, const ExrFrameInfo& info);

// SMPTE 12M time code of `frame` counted from 00:00:00:00 at `fps` (non-drop), packed as
// OpenEXR's timeCode attribute (time and flags, user data); empty for rates 12M cannot count
// (above 60, or odd above 30).
std::optional<std::array<unsigned, 2>> smpte_timecode(int frame, int fps);

}  // namespace yuz
