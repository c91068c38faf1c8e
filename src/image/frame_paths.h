#pragma once
// Where a frame's files go. The scene's pattern (e.g. "frame.####.exr") names the scene-linear
// EXR; the graded EXR and the PNG preview share its name in subfolders, so every sequence reads
// the same in a compositor; the movie is named after the pattern's stem ("frame.mp4").

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene_desc.h"

namespace yuz {

// The pattern with its run of '#' replaced by the zero-padded frame number.
// Throws InputError ("output.pattern: ...") unless it has exactly one run of '#'.
std::string expand_frame_pattern(std::string_view pattern, int frame);

std::filesystem::path frame_path(const OutputDesc& output, int frame);
std::filesystem::path graded_frame_path(const OutputDesc& output, int frame);   // graded/
std::filesystem::path preview_frame_path(const OutputDesc& output, int frame);  // preview/*.png
// The preview sequence as ffmpeg's printf pattern, e.g. "<dir>/preview/frame.%04d.png".
std::filesystem::path preview_sequence_pattern(const OutputDesc& output);
std::filesystem::path movie_path(const OutputDesc& output);

}  // namespace yuz
