#include "schedule/frame_range.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <string>

#include "core/error.h"

namespace yuz {

namespace {

int parse_int(std::string_view text, std::string_view spec) {
    int value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        throw UsageError(fmt::format("--frames '{}': '{}' is not a frame number", spec, text));
    return value;
}

}  // namespace

std::vector<int> parse_frame_ranges(std::string_view spec, int first, int last) {
    std::vector<int> frames;
    std::size_t start = 0;
    while (start <= spec.size()) {
        std::size_t comma = spec.find(',', start);
        if (comma == std::string_view::npos) comma = spec.size();
        std::string_view part = spec.substr(start, comma - start);
        // A leading '-' would be a negative number, not a range: frames start at 0 or 1.
        std::size_t dash = part.find('-', 1);
        int a = 0, b = 0;
        if (dash == std::string_view::npos) {
            a = b = parse_int(part, spec);
        } else {
            a = parse_int(part.substr(0, dash), spec);
            b = parse_int(part.substr(dash + 1), spec);
        }
        if (a > b)
            throw UsageError(fmt::format("--frames '{}': range {}-{} runs backwards", spec, a, b));
        if (a < first || b > last)
            throw UsageError(fmt::format("--frames '{}': the clip has frames {}-{}", spec, first, last));
        for (int f = a; f <= b; ++f) frames.push_back(f);
        start = comma + 1;
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

}  // namespace yuz
