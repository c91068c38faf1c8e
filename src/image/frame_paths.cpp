#include "image/frame_paths.h"

#include <fmt/core.h>

#include "core/error.h"

namespace yuz {

namespace {

struct PatternParts {
    std::string before, after;
    std::size_t padding = 0;
};

PatternParts split_pattern(std::string_view pattern) {
    const auto first = pattern.find('#');
    const auto last = pattern.find_last_of('#');
    if (first == std::string_view::npos)
        throw InputError(fmt::format(
            "output.pattern: '{}' has no '#' for the frame number (e.g. frame.####.exr)", pattern));
    if (pattern.substr(first, last - first + 1).find_first_not_of('#') != std::string_view::npos)
        throw InputError(fmt::format("output.pattern: '{}' has more than one run of '#'", pattern));
    if (pattern.find('/') != std::string_view::npos)
        throw InputError(fmt::format(
            "output.pattern: '{}' is a file name; put folders in output.directory", pattern));
    return {std::string(pattern.substr(0, first)), std::string(pattern.substr(last + 1)),
            last - first + 1};
}

std::string with_extension(std::string name, const std::string& ext) {
    return std::filesystem::path(name).replace_extension(ext).string();
}

}  // namespace

std::string expand_frame_pattern(std::string_view pattern, int frame) {
    const auto p = split_pattern(pattern);
    return fmt::format("{}{:0{}d}{}", p.before, frame, p.padding, p.after);
}

std::filesystem::path frame_path(const OutputDesc& output, int frame) {
    return output.directory / expand_frame_pattern(output.pattern, frame);
}

std::filesystem::path graded_frame_path(const OutputDesc& output, int frame) {
    return output.directory / "graded" / expand_frame_pattern(output.pattern, frame);
}

std::filesystem::path preview_frame_path(const OutputDesc& output, int frame) {
    return output.directory / "preview" /
           with_extension(expand_frame_pattern(output.pattern, frame), ".png");
}

std::filesystem::path preview_sequence_pattern(const OutputDesc& output) {
    const auto p = split_pattern(output.pattern);
    // '%' is ffmpeg's own escape character.
    auto escape = [](std::string s) {
        std::string out;
        for (char c : s) out += c == '%' ? std::string("%%") : std::string(1, c);
        return out;
    };
    return output.directory / "preview" /
           with_extension(escape(p.before) + fmt::format("%0{}d", p.padding) + escape(p.after),
                          ".png");
}

std::filesystem::path movie_path(const OutputDesc& output) {
    std::string stem = split_pattern(output.pattern).before;
    while (!stem.empty() && (stem.back() == '.' || stem.back() == '_' || stem.back() == '-'))
        stem.pop_back();
    if (stem.empty()) stem = "preview";
    return output.directory / (stem + ".mp4");
}

}  // namespace yuz
