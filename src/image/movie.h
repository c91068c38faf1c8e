#pragma once
// The preview movie: an H.264 MP4 of a clip's PNG previews at the clip's frame rate, with an
// optional WAV soundtrack, made by the ffmpeg program (Debian package ffmpeg).

#include <filesystem>
#include <string>
#include <vector>

namespace yuz {

struct MovieRequest {
    std::filesystem::path frames;  // printf-style PNG pattern (preview_sequence_pattern)
    int first_frame = 1;
    int frame_count = 0;  // frames from first_frame on
    int fps = 25;
    std::filesystem::path audio;    // a WAV file to mux in; empty for a silent movie
    std::filesystem::path output;   // the .mp4, written atomically
    std::string ffmpeg = "ffmpeg";  // the program (looked up on PATH)
};

// The ffmpeg argument vector for `request` writing to `output` (exposed for tests and logs).
std::vector<std::string> movie_command(const MovieRequest& request,
                                       const std::filesystem::path& output);

// Throws InputError when the audio file is missing or ffmpeg is not installed, std::runtime_error when ffmpeg
// installed or fails (with the end of its error output).
void make_movie(const MovieRequest& request);

}  // namespace yuz
