#pragma once
// Is a frame on disk complete and valid? Resume trusts only frames that pass: the file opens,
// has the expected size and channels, was finished by yuz's writer for this frame (and scene),
// and every pixel of every part reads back (a truncated file fails here).

#include <filesystem>
#include <string>
#include <vector>

namespace yuz {

struct ExpectedFrame {
    int width = 0, height = 0;
    int frame = 0;
    std::vector<std::string> channels;  // every channel, any order (see exr_channel_names)
    std::string scene_hash;             // empty: not checked
};

struct FrameCheck {
    bool complete = false;
    std::string reason;  // why not, for the log ("missing", "truncated: ...", ...)
};

FrameCheck check_frame(const std::filesystem::path& path, const ExpectedFrame& expected);
bool is_complete_frame(const std::filesystem::path& path, const ExpectedFrame& expected);

}  // namespace yuz
