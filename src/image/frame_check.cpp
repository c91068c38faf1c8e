#include "image/frame_check.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <algorithm>
#include <set>

namespace yuz {

namespace {

FrameCheck check_exr(const std::filesystem::path& path, const ExpectedFrame& expected) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return {false, "missing"};
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return {false, "unreadable: " + OIIO::geterror()};

    std::set<std::string> channels;
    std::vector<float> pixels;
    for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.width != expected.width || spec.height != expected.height)
            return {false, fmt::format("size {}x{}, expected {}x{}", spec.width, spec.height,
                                       expected.width, expected.height)};
        if (sub == 0) {
            if (spec.get_int_attribute("yuz:complete", 0) != 1)
                return {false, "not marked complete by yuz"};
            if (spec.get_int_attribute("yuz:frame", -1) != expected.frame)
                return {false,
                        fmt::format("holds frame {}", spec.get_int_attribute("yuz:frame", -1))};
            if (!expected.scene_hash.empty() &&
                spec.get_string_attribute("yuz:sceneHash") != expected.scene_hash)
                return {false, "rendered from a different scene"};
        }
        channels.insert(spec.channelnames.begin(), spec.channelnames.end());
        pixels.resize(spec.image_pixels() * static_cast<std::size_t>(spec.nchannels));
        if (!in->read_image(sub, 0, 0, spec.nchannels, OIIO::TypeFloat, pixels.data()))
            return {false, "truncated or damaged: " + in->geterror()};
    }
    const std::set<std::string> want(expected.channels.begin(), expected.channels.end());
    if (channels != want) {
        std::vector<std::string> missing;
        std::set_difference(want.begin(), want.end(), channels.begin(), channels.end(),
                            std::back_inserter(missing));
        return {false, missing.empty() ? "has channels the scene no longer asks for"
                                       : "lacks channel " + missing.front()};
    }
    return {true, ""};
}

}  // namespace

FrameCheck check_frame(const std::filesystem::path& path, const ExpectedFrame& expected) {
    try {
        return check_exr(path, expected);
    } catch (const std::exception& e) {
        // A damaged file may make the EXR library throw; for resume it is just not complete.
        return {false, std::string("damaged: ") + e.what()};
    }
}

bool is_complete_frame(const std::filesystem::path& path, const ExpectedFrame& expected) {
    return check_frame(path, expected).complete;
}

}  // namespace yuz
